//! The action families the library can perform, with stable names for the CLI.

use cinecam::error::{Error, Result};

macro_rules! families {
    ($($variant:ident => $name:literal,)*) => {
        /// One kind of action; every family is parametric and seeded.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum ActionFamily { $($variant,)* }

        impl ActionFamily {
            pub const ALL: &'static [ActionFamily] = &[$(ActionFamily::$variant,)*];

            /// The snake_case name used on the command line and in clip files.
            pub fn name(self) -> &'static str {
                match self { $(ActionFamily::$variant => $name,)* }
            }
        }
    };
}

families! {
    Idle => "idle",
    Talk => "talk",
    Agree => "agree",
    RefuseShake => "refuse_head_shake",
    RefuseWaveOff => "refuse_wave_off",
    Shrug => "shrug",
    Point => "point",
    Wave => "wave",
    Beckon => "beckon",
    Curse => "curse",
    FistShake => "fist_shake",
    CrossArms => "cross_arms",
    HandsOnHips => "hands_on_hips",
    Clap => "clap",
    Bow => "bow",
    Salute => "salute",
    LookAround => "look_around",
    TurnAround => "turn_around",
    StepBack => "step_back",
    Flinch => "flinch",
    Tremble => "tremble",
    Sob => "sob",
    Laugh => "laugh",
    Stretch => "stretch",
    RiseFromChair => "rise_from_chair",
    SitDown => "sit_down",
    StandToLie => "stand_to_lie",
    LieToStand => "lie_to_stand",
    Kneel => "kneel",
    Crouch => "crouch",
    StumbleFall => "stumble_and_fall",
    Jump => "jump",
    Walk => "walk",
    WalkCurved => "walk_curved",
    WalkStopStart => "walk_stop_start",
    Run => "run",
    Pace => "pace",
    Sneak => "sneak",
    DanceStep => "dance_step",
    Punch => "punch",
    Kick => "kick",
    Push => "push",
}

impl ActionFamily {
    pub fn from_name(name: &str) -> Result<ActionFamily> {
        let key = name.trim().to_ascii_lowercase().replace(['-', ' '], "_");
        ActionFamily::ALL
            .iter()
            .copied()
            .find(|f| f.name() == key)
            .ok_or_else(|| {
                let names: Vec<&str> = ActionFamily::ALL.iter().map(|f| f.name()).collect();
                Error::invalid(format!(
                    "unknown action family '{name}'; expected one of: {}",
                    names.join(", ")
                ))
            })
    }

    /// Whether the feet stay on the ground for the whole clip (one at least
    /// planted in every frame), so a floating or sliding foot is an error.
    pub fn always_supported(self) -> bool {
        use ActionFamily::*;
        !matches!(self, StandToLie | LieToStand | StumbleFall | Jump | Run)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_are_unique() {
        assert!(ActionFamily::ALL.len() >= 40);
        for f in ActionFamily::ALL {
            assert_eq!(ActionFamily::from_name(f.name()).unwrap(), *f);
        }
        assert_eq!(
            ActionFamily::from_name("Stand-To-Lie").unwrap(),
            ActionFamily::StandToLie
        );
        let err = ActionFamily::from_name("moonwalk").unwrap_err();
        assert!(err.message.contains("idle"));
    }
}
