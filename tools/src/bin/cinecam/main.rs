//! The `cinecam` command line: thin wrappers over the library's core functions.

mod adjust;
mod bench;
mod common;
mod dataset;
mod direct;
mod eval;
mod eval_adjust;
mod examples;
mod generate;
mod import;
mod keep_in_frame;
mod motion;
mod preview;

use clap::{Parser, Subcommand};

/// `cinecam --version`: the release and the C ABI version hosts check (`cinecam_abi_version`).
/// Built once per run (clap wants a `'static` string).
fn version() -> &'static str {
    Box::leak(format!("{} (C ABI {})", env!("CARGO_PKG_VERSION"), cinecam::ffi::CINECAM_ABI_VERSION).into_boxed_str())
}

#[derive(Parser)]
#[command(
    name = "cinecam",
    version = version(),
    about = "An automatic virtual cinematographer: rule-of-thirds camera adjustment and camera trajectories for an actor's motion.",
    after_help = "Examples:\n  cinecam shoot examples/standing_talk.json --out shot/\n  cinecam generate examples/walking_past.json --emotion 1.5 --out traj.json\n  cinecam adjust examples/standing_talk.json\n  cinecam adjust examples/lying.json --json\n  cinecam direct examples/walking_past.json --emotion 1.5 --out shot.json\n  cinecam import ../shared/mocap/bandai-1/data/dataset-1_walk_normal_001.bvh --out walk.json\n  cinecam motion agree --seed 3 --out agree.json\n  cinecam eval adjust --pairs 10000 --seed 1\n  cinecam eval shots ../shared/mocap/bandai-1/data --json shots.json\n  cinecam bench\n  cinecam examples --out examples\n\nConventions (Unity's: left-handed, +Y up, metres, degrees) are in docs/CONVENTIONS.md;\nthe scene format is in docs/SCENE_FORMAT.md."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    Shoot(generate::ShootArgs),
    Generate(generate::GenerateArgs),
    Adjust(adjust::Args),
    Direct(direct::Args),
    Dataset(dataset::Args),
    Import(import::Args),
    Motion(motion::Args),
    Preview(preview::Args),
    Eval(eval::Args),
    Bench(bench::Args),
    Examples(examples::Args),
}

fn main() {
    common::exit_quietly_on_broken_pipe();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Shoot(a) => generate::run_shoot(a),
        Command::Generate(a) => generate::run_generate(a),
        Command::Adjust(a) => adjust::run(a),
        Command::Direct(a) => direct::run(a),
        Command::Dataset(a) => dataset::run(a),
        Command::Import(a) => import::run(a),
        Command::Motion(a) => motion::run(a),
        Command::Preview(a) => preview::run(a),
        Command::Eval(a) => eval::run(a),
        Command::Bench(a) => bench::run(a),
        Command::Examples(a) => examples::run(a),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
