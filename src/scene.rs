//! The scene and trajectory JSON formats (docs/SCENE_FORMAT.md). Parsing walks
//! a `serde_json::Value` by hand so every error names its place, e.g.
//! `actor.frames[12][3]: expected 6 numbers, got 5`.

use serde_json::{Map, Value, json};

use crate::composition::{self, CompositionParams};
use crate::error::{Error, Result};
use crate::full_shot::full_shot_camera;
use crate::intrinsics::{GateFit, Intrinsics};
use crate::limits::{EMOTION_MAX, EMOTION_MIN, FPS_MAX, FPS_MIN, MAX_FRAMES, emotion_in_range, fps_in_range};
use crate::placement::Placement;
use crate::pose::Pose;
use crate::screenplay::{self, Segment, Transition};
use crate::shot_size::{self, ShotSize};
use crate::skeleton::{JOINT_COUNT, JOINT_NAMES, Joint};

pub const SCENE_FORMAT: &str = "cinecam-scene";
pub const TRAJECTORY_FORMAT: &str = "cinecam-trajectory";
pub const FORMAT_VERSION: u64 = 1;

#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub name: String,
    pub fps: f32,
    pub intrinsics: Intrinsics,
    /// 0.05 <= E <= 3 (`limits`): below 1 relaxed, above 1 tense.
    pub emotion: f32,
    pub camera: Placement,
    /// The shot size to frame (`shot` in the file; absent or "keep": the camera's own).
    pub shot: Option<ShotSize>,
    pub actor_name: String,
    pub frames: Vec<Pose>,
    /// Further actors on the same timeline (`actors` in the file), for screenplays.
    pub other_actors: Vec<(String, Vec<Pose>)>,
    /// The screenplay's segments; empty means one continuous shot of the first actor.
    pub segments: Vec<Segment>,
}

fn field<'a>(obj: &'a Map<String, Value>, key: &str, path: &str) -> Result<&'a Value> {
    obj.get(key).ok_or_else(|| Error::parse(format!("{path}: missing required field \"{key}\"")))
}

fn object<'a>(v: &'a Value, path: &str) -> Result<&'a Map<String, Value>> {
    v.as_object().ok_or_else(|| Error::parse(format!("{path}: expected an object, got {}", kind(v))))
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

fn number(v: &Value, path: &str) -> Result<f32> {
    let x = v.as_f64().ok_or_else(|| Error::parse(format!("{path}: expected a number, got {}", kind(v))))?;
    let f = x as f32;
    if !f.is_finite() {
        return Err(Error::parse(format!("{path}: {x} does not fit a 32-bit float")));
    }
    Ok(f)
}

fn numbers<const N: usize>(v: &Value, path: &str) -> Result<[f32; N]> {
    let a = v.as_array().ok_or_else(|| Error::parse(format!("{path}: expected {N} numbers, got {}", kind(v))))?;
    if a.len() != N {
        return Err(Error::parse(format!("{path}: expected {N} numbers, got {}", a.len())));
    }
    let mut out = [0.0; N];
    for (i, x) in a.iter().enumerate() {
        out[i] = number(x, &format!("{path}[{i}]"))?;
    }
    Ok(out)
}

fn optional<'a>(obj: &'a Map<String, Value>, key: &str) -> Option<&'a Value> {
    obj.get(key).filter(|v| !v.is_null())
}

/// JSON text as a value. A leading byte-order mark (what Windows editors save) is skipped;
/// errors say the line and column.
fn parse_json(text: &str) -> Result<Value> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    serde_json::from_str(text).map_err(|e| Error::parse(format!("line {}, column {}: {e}", e.line(), e.column())))
}

/// An optional string field: absent gives `default`, anything but a string is refused (a
/// number where a name belongs is a mistake to report, not to read as the default).
fn optional_str<'a>(obj: &'a Map<String, Value>, key: &str, default: &'a str, path: &str) -> Result<&'a str> {
    match optional(obj, key) {
        None => Ok(default),
        Some(v) => v.as_str().ok_or_else(|| Error::parse(format!("{path}: expected a string, got {}", kind(v)))),
    }
}

fn parse_intrinsics(v: &Value, path: &str) -> Result<Intrinsics> {
    let o = object(v, path)?;
    let mut i = Intrinsics::default();
    if let Some(f) = optional(o, "focal_length_mm") {
        i.focal_length_mm = number(f, &format!("{path}.focal_length_mm"))?;
    }
    if let Some(s) = optional(o, "sensor_size_mm") {
        [i.sensor_width_mm, i.sensor_height_mm] = numbers::<2>(s, &format!("{path}.sensor_size_mm"))?;
    }
    if let Some(r) = optional(o, "resolution_px") {
        let [w, h] = numbers::<2>(r, &format!("{path}.resolution_px"))?;
        for (x, axis) in [(w, 0), (h, 1)] {
            if x.fract() != 0.0 || x < 1.0 || x > crate::intrinsics::MAX_RESOLUTION_PX as f32 {
                return Err(Error::parse(format!(
                    "{path}.resolution_px[{axis}]: expected a whole number of pixels in 1..={}, got {x}",
                    crate::intrinsics::MAX_RESOLUTION_PX
                )));
            }
        }
        (i.width_px, i.height_px) = (w as u32, h as u32);
    }
    if let Some(g) = optional(o, "gate_fit") {
        let name = g.as_str().ok_or_else(|| Error::parse(format!("{path}.gate_fit: expected a string, got {}", kind(g))))?;
        i.gate_fit = GateFit::from_name(name).ok_or_else(|| {
            Error::parse(format!("{path}.gate_fit: unknown gate fit \"{name}\"; expected vertical, horizontal, fill or overscan"))
        })?;
    }
    if let Some(n) = optional(o, "near_clip_m") {
        i.near_clip_m = number(n, &format!("{path}.near_clip_m"))?;
    }
    i.validate().map_err(|e| Error::parse(e.message.replacen("intrinsics", path, 1)))?;
    Ok(i)
}

fn parse_frames(v: &Value, path: &str) -> Result<Vec<Pose>> {
    let frames = v.as_array().ok_or_else(|| Error::parse(format!("{path}: expected an array of frames, got {}", kind(v))))?;
    if frames.is_empty() {
        return Err(Error::parse(format!("{path}: expected at least one frame, got 0")));
    }
    if frames.len() > MAX_FRAMES {
        return Err(Error::parse(format!("{path}: {} frames is more than the maximum of {MAX_FRAMES}; split the shot", frames.len())));
    }
    frames
        .iter()
        .enumerate()
        .map(|(t, f)| {
            let fp = format!("{path}[{t}]");
            let joints = f.as_array().ok_or_else(|| Error::parse(format!("{fp}: expected {JOINT_COUNT} joints, got {}", kind(f))))?;
            if joints.len() != JOINT_COUNT {
                return Err(Error::parse(format!("{fp}: expected {JOINT_COUNT} joints, got {}", joints.len())));
            }
            let mut pose = Pose { joints: [Placement::default(); JOINT_COUNT] };
            for (j, joint) in joints.iter().enumerate() {
                pose.joints[j] = Placement::from_array(numbers::<6>(joint, &format!("{fp}[{j}]"))?);
            }
            Ok(pose)
        })
        .collect()
}

/// An emotion E in the range the director and the networks accept, named by `path`.
fn emotion_value(v: &Value, path: &str) -> Result<f32> {
    let e = number(v, path)?;
    if emotion_in_range(e) {
        Ok(e)
    } else {
        Err(Error::parse(format!("{path}: expected {EMOTION_MIN} <= E <= {EMOTION_MAX} (below 1 relaxed, above 1 tense), got {e}")))
    }
}

/// A `shot` field: a size name or "keep"; absent gives `default`.
fn shot_value(o: &Map<String, Value>, place: &str, default: Option<ShotSize>) -> Result<Option<ShotSize>> {
    match optional(o, "shot") {
        None => Ok(default),
        Some(v) => {
            let name = v.as_str().ok_or_else(|| Error::parse(format!("{place}: expected a shot name (long, full, medium-long, medium, medium-close, close-up or keep), got {}", kind(v))))?;
            ShotSize::parse(name, place).map_err(|e| Error::parse(e.message))
        }
    }
}

fn parse_segments(v: &Value, default_emotion: f32, default_shot: Option<ShotSize>) -> Result<Vec<Segment>> {
    let list = v.as_array().ok_or_else(|| Error::parse(format!("segments: expected an array of segments, got {}", kind(v))))?;
    list.iter()
        .enumerate()
        .map(|(i, s)| {
            let place = format!("segments[{i}]");
            let o = object(s, &place)?;
            let actor = optional(o, "actor").map(|a| a.as_u64().ok_or_else(|| Error::parse(format!("{place}.actor: expected an actor index"))));
            let actor = actor.transpose()?.unwrap_or(0) as usize;
            let [start, end] = numbers::<2>(field(o, "frames", &place)?, &format!("{place}.frames"))?;
            if start < 0.0 || end < 0.0 || start.fract() != 0.0 || end.fract() != 0.0 {
                return Err(Error::parse(format!("{place}.frames: expected two whole frame numbers [start, end)")));
            }
            let emotion = optional(o, "emotion").map(|e| emotion_value(e, &format!("{place}.emotion"))).transpose()?.unwrap_or(default_emotion);
            let transition = match optional_str(o, "transition", "cut", &format!("{place}.transition"))? {
                "continue" => Transition::Continue,
                "cut" => Transition::Cut,
                other => return Err(Error::parse(format!("{place}.transition: expected \"continue\" or \"cut\", got \"{other}\""))),
            };
            let camera = optional(o, "camera").map(|c| numbers::<6>(c, &format!("{place}.camera")).map(Placement::from_array)).transpose()?;
            let shot = shot_value(o, &format!("{place}.shot"), default_shot)?;
            Ok(Segment { actor, start: start as usize, end: end as usize, emotion, transition, camera, shot })
        })
        .collect()
}

impl Scene {
    pub fn from_json(text: &str) -> Result<Scene> {
        Scene::from_value(&parse_json(text)?)
    }

    pub fn from_value(value: &Value) -> Result<Scene> {
        let root = object(value, "scene")?;
        let format = field(root, "format", "scene")?;
        if format.as_str() != Some(SCENE_FORMAT) {
            return Err(Error::parse(format!("format: expected \"{SCENE_FORMAT}\", got {format}")));
        }
        let version = field(root, "version", "scene")?;
        if version.as_u64() != Some(FORMAT_VERSION) {
            return Err(Error::parse(format!("version: this build reads version {FORMAT_VERSION}, got {version}")));
        }
        let fps = optional(root, "fps").map(|v| number(v, "fps")).transpose()?.unwrap_or(30.0);
        if !fps_in_range(fps) {
            return Err(Error::parse(format!("fps: expected a frame rate from {FPS_MIN} to {FPS_MAX}, got {fps}")));
        }
        let intrinsics = optional(root, "intrinsics").map(|v| parse_intrinsics(v, "intrinsics")).transpose()?.unwrap_or_default();
        let emotion = optional(root, "emotion").map(|v| emotion_value(v, "emotion")).transpose()?.unwrap_or(1.0);
        let camera = Placement::from_array(numbers::<6>(field(root, "camera", "scene")?, "camera")?);
        let actor = object(field(root, "actor", "scene")?, "actor")?;
        let actor_name = optional_str(actor, "name", "actor", "actor.name")?.to_string();
        let frames = parse_frames(field(actor, "frames", "actor")?, "actor.frames")?;
        let name = optional_str(root, "name", "", "name")?.to_string();
        let mut other_actors = Vec::new();
        if let Some(list) = optional(root, "actors") {
            let list = list.as_array().ok_or_else(|| Error::parse(format!("actors: expected an array of actors, got {}", kind(list))))?;
            for (k, a) in list.iter().enumerate() {
                let place = format!("actors[{k}]");
                let o = object(a, &place)?;
                let n = optional_str(o, "name", "", &format!("{place}.name"))?.to_string();
                let f = parse_frames(field(o, "frames", &place)?, &format!("{place}.frames"))?;
                if f.len() != frames.len() {
                    return Err(Error::parse(format!("{place}.frames: {} frames, but actor.frames has {}; actors share one timeline", f.len(), frames.len())));
                }
                other_actors.push((n, f));
            }
        }
        let shot = shot_value(root, "shot", None)?;
        let segments = match optional(root, "segments") {
            Some(v) => parse_segments(v, emotion, shot)?,
            None => Vec::new(),
        };
        screenplay::validate(&segments, if segments.is_empty() { 0 } else { frames.len() }, 1 + other_actors.len())
            .map_err(|e| Error::parse(e.message))?;
        Ok(Scene { name, fps, intrinsics, emotion, camera, shot, actor_name, frames, other_actors, segments })
    }

    /// A scene for `frames` at `fps` with the default intrinsics and a rough three-quarter
    /// full-shot camera (30° to the actor's right), ready to be adjusted and directed.
    pub fn from_motion(name: &str, frames: Vec<Pose>, fps: f32, emotion: f32) -> Result<Scene> {
        let first = frames.first().ok_or_else(|| Error::length("motion: expected at least one frame, got 0"))?;
        crate::limits::check_fps(fps, "fps")?;
        crate::limits::check_emotion(emotion, "emotion")?;
        if frames.len() > MAX_FRAMES {
            return Err(Error::length(format!("motion: {} frames is more than the maximum of {MAX_FRAMES}; split the shot", frames.len())));
        }
        let intrinsics = Intrinsics::default();
        let camera = full_shot_camera(first, &intrinsics, 30.0);
        Ok(Scene { name: name.to_string(), fps, intrinsics, emotion, camera, shot: None, actor_name: name.to_string(), frames, other_actors: Vec::new(), segments: Vec::new() })
    }

    pub fn to_value(&self) -> Value {
        let frames: Vec<Value> = self.frames.iter().map(|p| Value::Array(p.joints.iter().map(|j| placement_json(j)).collect())).collect();
        let mut v = json!({
            "format": SCENE_FORMAT,
            "version": FORMAT_VERSION,
            "name": self.name,
            "fps": self.fps,
            "intrinsics": intrinsics_json(&self.intrinsics),
            "emotion": self.emotion,
            "camera": placement_json(&self.camera),
            "actor": { "name": self.actor_name, "joints": JOINT_NAMES, "frames": frames },
        });
        if let Some(size) = self.shot {
            v["shot"] = json!(size.name());
        }
        if !self.other_actors.is_empty() {
            v["actors"] = self
                .other_actors
                .iter()
                .map(|(n, f)| json!({"name": n, "frames": f.iter().map(|p| Value::Array(p.joints.iter().map(placement_json).collect())).collect::<Vec<_>>()}))
                .collect();
        }
        if !self.segments.is_empty() {
            v["segments"] = self
                .segments
                .iter()
                .map(|s| {
                    let mut o = json!({"actor": s.actor, "frames": [s.start, s.end], "emotion": s.emotion, "transition": s.transition.name()});
                    if let Some(c) = &s.camera {
                        o["camera"] = placement_json(c);
                    }
                    if s.shot != self.shot {
                        o["shot"] = json!(ShotSize::name_or_keep(s.shot));
                    }
                    o
                })
                .collect();
        }
        v
    }

    /// Every actor's frames, the first actor first.
    pub fn actors(&self) -> Vec<&[Pose]> {
        std::iter::once(self.frames.as_slice()).chain(self.other_actors.iter().map(|(_, f)| f.as_slice())).collect()
    }

    /// The segments to shoot: the screenplay's, or one continuous shot of the first actor.
    pub fn shot_segments(&self) -> Vec<Segment> {
        if self.segments.is_empty() {
            vec![Segment { actor: 0, start: 0, end: self.frames.len(), emotion: self.emotion, transition: Transition::Cut, camera: Some(self.camera), shot: self.shot }]
        } else {
            self.segments.clone()
        }
    }

    /// The pose the camera frames at frame `t`: the focused actor of that frame's segment.
    pub fn focused_pose(&self, t: usize) -> &Pose {
        let actor = self.segments.iter().find(|s| (s.start..s.end).contains(&t)).map_or(0, |s| s.actor);
        if actor == 0 { &self.frames[t] } else { &self.other_actors[actor - 1].1[t] }
    }

    /// [`screenplay::shoot_segments`] over the scene's segments (one continuous shot when it
    /// has none): the first cut starts from the scene's camera, later cuts without a camera
    /// from a full shot of their focused actor. A cut with a shot size is dollied to it
    /// and put on a third by `adjust` ([`shot_size::frame_and_adjust`], the scene's lens kept).
    pub fn shoot(
        &self,
        mut adjust: impl FnMut(&Pose, &Placement) -> Result<Placement>,
        shoot: impl FnMut(&[Pose], f32, &Placement) -> Result<Vec<Placement>>,
    ) -> Result<Vec<Placement>> {
        let rough = |i: usize, pose: &Pose| if i == 0 { self.camera } else { full_shot_camera(pose, &self.intrinsics, 30.0) };
        let sized = |pose: &Pose, rough: &Placement, shot: Option<ShotSize>| match shot {
            None => adjust(pose, rough),
            Some(size) => shot_size::frame_and_adjust(pose, rough, &self.intrinsics, size, &shot_size::ShotOptions::default(), |c, _| adjust(pose, c)).map(|s| s.adjusted),
        };
        screenplay::shoot_segments(&self.shot_segments(), &self.actors(), rough, sized, shoot)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string(&self.to_value()).expect("a Value always serialises")
    }
}

/// Rounds to 0.01 mm / 0.00001° so files stay small and stable.
fn rounded(x: f32) -> f64 {
    (x as f64 * 1e5).round() / 1e5
}

pub fn placement_json(p: &Placement) -> Value {
    Value::Array(p.to_array().iter().map(|x| json!(rounded(*x))).collect())
}

pub fn intrinsics_json(i: &Intrinsics) -> Value {
    json!({
        "focal_length_mm": rounded(i.focal_length_mm),
        "sensor_size_mm": [rounded(i.sensor_width_mm), rounded(i.sensor_height_mm)],
        "resolution_px": [i.width_px, i.height_px],
        "gate_fit": i.gate_fit.name(),
        "near_clip_m": rounded(i.near_clip_m),
    })
}

/// Reads a trajectory file's `source` name and cameras (the rest is informative).
pub fn trajectory_from_json(text: &str) -> Result<(String, Vec<Placement>)> {
    let value = parse_json(text)?;
    let root = object(&value, "trajectory")?;
    let format = field(root, "format", "trajectory")?;
    if format.as_str() != Some(TRAJECTORY_FORMAT) {
        return Err(Error::parse(format!("format: expected \"{TRAJECTORY_FORMAT}\", got {format}")));
    }
    let source = optional_str(root, "source", "trajectory", "source")?.to_string();
    let cameras = field(root, "cameras", "trajectory")?
        .as_array()
        .ok_or_else(|| Error::parse("cameras: expected an array of cameras"))?
        .iter()
        .enumerate()
        .map(|(t, c)| numbers::<6>(c, &format!("cameras[{t}]")).map(Placement::from_array))
        .collect::<Result<Vec<_>>>()?;
    Ok((source, cameras))
}

/// A camera trajectory for a scene, with per-frame composition metrics.
pub fn trajectory_value(scene: &Scene, cameras: &[Placement], source: &str, params: &CompositionParams) -> Result<Value> {
    if cameras.len() != scene.frames.len() {
        return Err(Error::length(format!(
            "cameras: expected one camera per scene frame ({}), got {}",
            scene.frames.len(),
            cameras.len()
        )));
    }
    let mut metrics = Vec::with_capacity(cameras.len());
    let (mut on_third, mut full, mut rotsft_sum, mut counted) = (0usize, 0usize, 0.0f64, 0usize);
    let tolerance = 0.03 * scene.intrinsics.width_px as f32;
    let mut sizes = std::collections::BTreeMap::new();
    let (mut joint_line_cuts, mut headroom_sum, mut headroom_count) = (0usize, 0.0f64, 0usize);
    for (t, cam) in cameras.iter().enumerate() {
        let c = composition::evaluate(scene.focused_pose(t), cam, &scene.intrinsics, params);
        let all_visible = c.visible.iter().all(|v| *v);
        full += all_visible as usize;
        if let Some(d) = c.rotsft_px {
            rotsft_sum += d as f64;
            counted += 1;
            on_third += (d <= tolerance) as usize;
        }
        // The head joint's pixel, on frame or not (null behind the camera): what a
        // keep-in-frame check needs beside the body centre, which is on frame by construction.
        let head = c.projected[Joint::Head.index()];
        let framing = shot_size::measure_composed(scene.focused_pose(t), cam, &scene.intrinsics, &c);
        *sizes.entry(ShotSize::name_or_none(framing.size)).or_insert(0usize) += 1;
        joint_line_cuts += framing.cut_at.is_some() as usize;
        if let Some(h) = framing.headroom {
            (headroom_sum, headroom_count) = (headroom_sum + h as f64, headroom_count + 1);
        }
        metrics.push(json!({
            "frame": t,
            "rotsft_px": c.rotsft_px.map(rounded),
            "body_centre_px": c.body_centre.map(|b| [rounded(b.x), rounded(b.y)]),
            "head_px": (head.depth > 0.0).then(|| [rounded(head.uv.x), rounded(head.uv.y)]),
            "visible_joints": c.visible_count(),
            "shot_side": c.side.name(),
            "shot_size": framing.size.map(ShotSize::name),
            "headroom": framing.headroom.map(rounded),
            "lead_room": framing.lead_room.map(rounded),
            "cut_at": framing.cut_at.map(shot_size::joint_line_name),
        }));
    }
    let n = cameras.len() as f64;
    Ok(json!({
        "format": TRAJECTORY_FORMAT,
        "version": FORMAT_VERSION,
        "scene": scene.name,
        "source": source,
        "fps": scene.fps,
        "cameras": cameras.iter().map(placement_json).collect::<Vec<_>>(),
        "metrics": metrics,
        "summary": {
            "frames": cameras.len(),
            "mean_rotsft_px": if counted > 0 { Some(rotsft_sum / counted as f64) } else { None },
            "frames_within_3pct_of_third": on_third as f64 / n,
            "frames_actor_fully_on_frame": full as f64 / n,
            "shot_sizes": sizes.iter().map(|(k, v)| (k.to_string(), json!(*v as f64 / n))).collect::<Map<String, Value>>(),
            "frames_cut_at_joint_line": joint_line_cuts as f64 / n,
            "mean_headroom": (headroom_count > 0).then(|| headroom_sum / headroom_count as f64),
        },
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn minimal(frames: &str) -> String {
        format!(r#"{{"format":"cinecam-scene","version":1,"camera":[0,1.5,4,180,5,0],"actor":{{"frames":{frames}}}}}"#)
    }

    fn frame_json() -> String {
        let joint = "[0,1,0,0,0,0]";
        format!("[{}]", vec![joint; 21].join(","))
    }

    #[test]
    fn minimal_scene_uses_documented_defaults() {
        let s = Scene::from_json(&minimal(&format!("[{}]", frame_json()))).unwrap();
        assert_eq!(s.fps, 30.0);
        assert_eq!(s.emotion, 1.0);
        assert_eq!(s.intrinsics, Intrinsics::default());
        assert_eq!(s.frames.len(), 1);
    }

    #[test]
    fn errors_name_their_place() {
        let bad_joint = frame_json().replacen("[0,1,0,0,0,0]", "[0,1,0,0,0]", 1);
        let text = minimal(&format!("[{},{}]", frame_json(), bad_joint));
        let e = Scene::from_json(&text).unwrap_err();
        assert_eq!(e.message, "actor.frames[1][0]: expected 6 numbers, got 5");
        let e = Scene::from_json(r#"{"format":"cinecam-scene","version":1,"camera":[0,0,0,0,0,"x"],"actor":{"frames":[]}}"#).unwrap_err();
        assert_eq!(e.message, "camera[5]: expected a number, got a string");
        let e = Scene::from_json("{\"format\": \n oops}").unwrap_err();
        assert!(e.message.starts_with("line 2, column 2"), "{}", e.message);
        let e = Scene::from_json(&minimal("[]")).unwrap_err();
        assert!(e.message.contains("at least one frame"));
    }

    #[test]
    fn round_trip() {
        let s = Scene::from_json(&minimal(&format!("[{}]", frame_json()))).unwrap();
        assert_eq!(Scene::from_json(&s.to_json()).unwrap(), s);
    }

    #[test]
    fn bad_values_are_refused() {
        let text = minimal(&format!("[{}]", frame_json())).replace("\"version\":1", "\"version\":1,\"emotion\":0");
        assert!(Scene::from_json(&text).unwrap_err().message.starts_with("emotion"));
        let text = minimal(&format!("[{}]", frame_json())).replace("\"version\":1", "\"version\":1,\"intrinsics\":{\"focal_length_mm\":-2}");
        assert!(Scene::from_json(&text).unwrap_err().message.starts_with("intrinsics.focal_length_mm"));
        let text = minimal(&format!("[{}]", frame_json())).replace("\"version\":1", "\"version\":2");
        assert!(Scene::from_json(&text).unwrap_err().message.starts_with("version"));
    }
}
