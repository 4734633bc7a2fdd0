//! BVH import and retargeting onto the 21-joint skeleton (in progress).
