"""cinecam_train: PyTorch definitions, training and export of cinecam's networks.

The contract with the Rust runtime is docs/MODELS.md; the training recipe is docs/TRAINING.md.
"""
__version__ = "0.1.0"
