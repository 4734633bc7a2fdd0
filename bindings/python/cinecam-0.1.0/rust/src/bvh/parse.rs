//! The BVH text format: a `HIERARCHY` of joints (offsets, channel lists, End
//! Sites) and a `MOTION` block with one line of channel values per frame.
//!
//! The parser works on bytes, never trusts a declared size (memory grows only
//! with the data actually present, so it is bounded by the input length), and
//! reports every problem as `line N: ...`.

use glam::Vec3;

use crate::error::{Error, Result};

/// More joints than any real skeleton (Daz rigs with fingers have ~70).
pub const MAX_JOINTS: usize = 1024;
/// About 23 hours at 120 fps; a larger declared count is refused outright.
pub const MAX_FRAMES: usize = 10_000_000;
/// Frame times outside this range (1 to 10,000 fps) are refused, which also
/// bounds how many frames resampling can produce from the data.
pub const FRAME_TIME_RANGE: (f64, f64) = (1e-4, 1.0);

/// One channel of a joint, in the order the file lists them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    Xposition,
    Yposition,
    Zposition,
    Xrotation,
    Yrotation,
    Zrotation,
}

impl Channel {
    fn from_token(token: &[u8]) -> Option<Channel> {
        let t = token.to_ascii_lowercase();
        Some(match t.as_slice() {
            b"xposition" => Channel::Xposition,
            b"yposition" => Channel::Yposition,
            b"zposition" => Channel::Zposition,
            b"xrotation" => Channel::Xrotation,
            b"yrotation" => Channel::Yrotation,
            b"zrotation" => Channel::Zrotation,
            _ => return None,
        })
    }

    /// The axis index (0 = X, 1 = Y, 2 = Z).
    pub fn axis(self) -> usize {
        match self {
            Channel::Xposition | Channel::Xrotation => 0,
            Channel::Yposition | Channel::Yrotation => 1,
            Channel::Zposition | Channel::Zrotation => 2,
        }
    }

    pub fn is_rotation(self) -> bool {
        matches!(self, Channel::Xrotation | Channel::Yrotation | Channel::Zrotation)
    }
}

/// A joint of the file's hierarchy; parents always precede their children.
#[derive(Clone, Debug, PartialEq)]
pub struct BvhJoint {
    pub name: String,
    pub parent: Option<usize>,
    /// Offset from the parent in the rest pose, in file units.
    pub offset: Vec3,
    pub channels: Vec<Channel>,
    /// Index of this joint's first channel within a frame's values.
    pub first_channel: usize,
    /// Offset of the first End Site below this joint, if any (tells the
    /// direction of a terminal bone such as a foot).
    pub end_site: Option<Vec3>,
}

/// A parsed file: hierarchy plus `frame_count × channel_count` values.
#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    pub joints: Vec<BvhJoint>,
    pub channel_count: usize,
    pub frame_count: usize,
    /// Seconds per frame, within [`FRAME_TIME_RANGE`]: exactly 1/rate when the written value is
    /// a common rate rounded to its decimals (see [`snap_frame_time`]).
    pub frame_time: f64,
    /// The frame time as the file wrote it.
    pub frame_time_written: f64,
    values: Vec<f32>,
}

/// Frame rates capture and animation files are written at; NTSC variants (× 1000/1001) of the
/// film and broadcast ones are added by [`snap_frame_time`].
const COMMON_RATES: [f64; 22] = [12.0, 15.0, 24.0, 25.0, 30.0, 48.0, 50.0, 60.0, 72.0, 90.0, 100.0, 120.0, 144.0, 150.0, 180.0, 200.0, 240.0, 250.0, 300.0, 360.0, 480.0, 1000.0];
const NTSC_RATES: [f64; 6] = [24.0, 30.0, 48.0, 60.0, 120.0, 240.0];

/// The frame time a written one stands for: when `written` is 1/rate for a common rate (120 fps
/// written 0.008333, 29.97 fps written 0.033367) rounded to its `decimals` places, and within
/// 0.1 % of it, 1/rate is used so a clip's span is exact; anything else is kept as written.
pub fn snap_frame_time(written: f64, decimals: usize) -> f64 {
    let half_unit = 0.5 * 10f64.powi(-(decimals.min(15) as i32));
    let ntsc = NTSC_RATES.iter().map(|r| r * 1000.0 / 1001.0);
    COMMON_RATES
        .iter()
        .copied()
        .chain(ntsc)
        .map(|r| 1.0 / r)
        .filter(|t| (t - written).abs() <= half_unit * (1.0 + 1e-9) && (t - written).abs() <= 1e-3 * written)
        .min_by(|a, b| (a - written).abs().total_cmp(&(b - written).abs()))
        .unwrap_or(written)
}

impl Bvh {
    /// The channel values of frame `t` (`t < frame_count`).
    pub fn frame(&self, t: usize) -> &[f32] {
        &self.values[t * self.channel_count..(t + 1) * self.channel_count]
    }
}

/// Splits the text into whitespace-separated tokens, counting lines.
struct Lexer<'a> {
    text: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Lexer<'a> {
    /// Next token and its line; `{` and `}` are always tokens of their own.
    fn next(&mut self) -> Option<(&'a [u8], usize)> {
        while let Some(&b) = self.text.get(self.pos) {
            match b {
                b'\n' => self.line += 1,
                b' ' | b'\t' | b'\r' | 0x0b | 0x0c => {}
                _ => break,
            }
            self.pos += 1;
        }
        let start = self.pos;
        let first = *self.text.get(start)?;
        self.pos += 1;
        if first != b'{' && first != b'}' {
            while let Some(&b) = self.text.get(self.pos) {
                if b.is_ascii_whitespace() || b == b'{' || b == b'}' {
                    break;
                }
                self.pos += 1;
            }
        }
        Some((&self.text[start..self.pos], self.line))
    }

    fn expect_token(&mut self, what: &str) -> Result<(&'a [u8], usize)> {
        self.next()
            .ok_or_else(|| Error::parse(format!("line {}: unexpected end of file, expected {what}", self.line)))
    }

    fn expect_keyword(&mut self, keyword: &str, context: &str) -> Result<usize> {
        let (tok, line) = self.expect_token(&format!("'{keyword}' {context}"))?;
        if tok.eq_ignore_ascii_case(keyword.as_bytes()) {
            Ok(line)
        } else {
            Err(Error::parse(format!("line {line}: expected '{keyword}' {context}, got {}", show(tok))))
        }
    }

    fn number(&mut self, what: &str) -> Result<f32> {
        let (tok, line) = self.expect_token(what)?;
        parse_f32(tok).ok_or_else(|| Error::parse(format!("line {line}: expected {what}, got {}", show(tok))))
    }

    fn vec3(&mut self, what: &str) -> Result<Vec3> {
        Ok(Vec3::new(self.number(what)?, self.number(what)?, self.number(what)?))
    }
}

/// A token for an error message: quoted, escaped, and cut short.
fn show(tok: &[u8]) -> String {
    let s = String::from_utf8_lossy(tok);
    if s.chars().count() > 40 {
        format!("{:?}...", s.chars().take(40).collect::<String>())
    } else {
        format!("{s:?}")
    }
}

/// A finite number; BVH writers use plain decimals and exponents (`1.2e-05`).
fn parse_f32(tok: &[u8]) -> Option<f32> {
    let v: f32 = std::str::from_utf8(tok).ok()?.parse().ok()?;
    v.is_finite().then_some(v)
}

enum Open {
    Joint(usize),
    EndSite(usize),
}

/// Parses a whole BVH file. Lines may end in LF, CRLF or a lone CR (classic Mac OS exports);
/// a UTF-8 byte-order mark before `HIERARCHY` is skipped.
pub fn parse_bvh(text: &[u8]) -> Result<Bvh> {
    let text = text.strip_prefix(b"\xef\xbb\xbf").unwrap_or(text);
    let lone_cr = |i: usize| text[i] == b'\r' && text.get(i + 1) != Some(&b'\n');
    let unix: Vec<u8>;
    let text = if (0..text.len()).any(lone_cr) {
        unix = (0..text.len()).map(|i| if lone_cr(i) { b'\n' } else { text[i] }).collect();
        &unix
    } else {
        text
    };
    let mut lx = Lexer { text, pos: 0, line: 1 };
    lx.expect_keyword("HIERARCHY", "at the start of the file")?;
    lx.expect_keyword("ROOT", "after HIERARCHY")?;
    let mut joints: Vec<BvhJoint> = Vec::new();
    let mut channel_count = 0;
    let mut stack: Vec<Open> = Vec::new();
    open_joint(&mut lx, &mut joints, &mut stack, None, "ROOT")?;
    while let Some(top) = stack.last() {
        let current = match top {
            Open::Joint(j) | Open::EndSite(j) => *j,
        };
        let in_end_site = matches!(top, Open::EndSite(_));
        let inside = if in_end_site {
            format!("End Site of '{}'", joints[current].name)
        } else {
            format!("joint '{}'", joints[current].name)
        };
        let Some((tok, line)) = lx.next() else {
            return Err(Error::parse(format!(
                "line {}: unexpected end of file inside {inside} (missing '}}')",
                lx.line
            )));
        };
        let upper = tok.to_ascii_uppercase();
        match upper.as_slice() {
            b"OFFSET" => {
                let v = lx.vec3("an OFFSET number")?;
                if in_end_site {
                    joints[current].end_site.get_or_insert(v);
                } else {
                    joints[current].offset = v;
                }
            }
            b"CHANNELS" if !in_end_site => {
                if !joints[current].channels.is_empty() {
                    return Err(Error::parse(format!("line {line}: second CHANNELS line in {inside}")));
                }
                let (ntok, nline) = lx.expect_token("a channel count")?;
                let n = std::str::from_utf8(ntok).ok().and_then(|s| s.parse::<usize>().ok());
                let n = match n {
                    Some(n) if n <= 6 => n,
                    _ => {
                        return Err(Error::parse(format!(
                            "line {nline}: expected a channel count from 0 to 6, got {}",
                            show(ntok)
                        )));
                    }
                };
                let mut channels = Vec::with_capacity(n);
                for _ in 0..n {
                    let (ctok, cline) = lx.expect_token("a channel name")?;
                    let c = Channel::from_token(ctok).ok_or_else(|| {
                        Error::parse(format!(
                            "line {cline}: expected a channel name (Xposition ... Zrotation), got {}",
                            show(ctok)
                        ))
                    })?;
                    if channels.contains(&c) {
                        return Err(Error::parse(format!("line {cline}: channel {c:?} listed twice")));
                    }
                    channels.push(c);
                }
                joints[current].first_channel = channel_count;
                channel_count += n;
                joints[current].channels = channels;
            }
            b"JOINT" if !in_end_site => {
                open_joint(&mut lx, &mut joints, &mut stack, Some(current), "JOINT")?;
            }
            b"END" if !in_end_site => {
                lx.expect_keyword("Site", "after End")?;
                lx.expect_keyword("{", "after End Site")?;
                stack.push(Open::EndSite(current));
            }
            b"}" => {
                stack.pop();
            }
            _ => {
                let expected = if in_end_site {
                    "OFFSET or '}'"
                } else {
                    "OFFSET, CHANNELS, JOINT, End Site or '}'"
                };
                return Err(Error::parse(format!("line {line}: expected {expected} in {inside}, got {}", show(tok))));
            }
        }
    }
    if channel_count == 0 {
        return Err(Error::parse(format!("line {}: the hierarchy declares no channels", lx.line)));
    }
    lx.expect_keyword("MOTION", "after the hierarchy")?;
    let declared_line = lx.expect_keyword("Frames:", "after MOTION")?;
    let (ftok, fline) = lx.expect_token("a frame count")?;
    let declared = std::str::from_utf8(ftok).ok().and_then(|s| s.parse::<u64>().ok()).ok_or_else(|| {
        Error::parse(format!("line {fline}: expected a frame count after 'Frames:', got {}", show(ftok)))
    })?;
    if declared > MAX_FRAMES as u64 {
        return Err(Error::parse(format!(
            "line {fline}: Frames: {declared} exceeds the limit of {MAX_FRAMES} frames"
        )));
    }
    let declared = declared as usize;
    lx.expect_keyword("Frame", "after the frame count")?;
    lx.expect_keyword("Time:", "after 'Frame'")?;
    let (ttok, tline) = lx.expect_token("a frame time")?;
    let ttext = std::str::from_utf8(ttok).ok();
    let frame_time = match ttext.and_then(|s| s.parse::<f64>().ok()) {
        Some(t) if t >= FRAME_TIME_RANGE.0 && t <= FRAME_TIME_RANGE.1 => t,
        _ => {
            return Err(Error::parse(format!(
                "line {tline}: expected a frame time from {} to {} seconds, got {}",
                FRAME_TIME_RANGE.0,
                FRAME_TIME_RANGE.1,
                show(ttok)
            )));
        }
    };
    // A frame time written in exponent form is taken as written; otherwise its decimals say
    // how finely it was rounded.
    let frame_time_written = frame_time;
    let frame_time = match ttext.filter(|s| !s.contains(['e', 'E'])) {
        Some(s) => snap_frame_time(frame_time, s.split_once('.').map_or(0, |(_, f)| f.bytes().take_while(u8::is_ascii_digit).count())),
        None => frame_time,
    };
    let values = parse_frames(text, lx.pos, lx.line, channel_count, declared, declared_line)?;
    Ok(Bvh { joints, channel_count, frame_count: declared, frame_time, frame_time_written, values })
}

fn open_joint(
    lx: &mut Lexer,
    joints: &mut Vec<BvhJoint>,
    stack: &mut Vec<Open>,
    parent: Option<usize>,
    keyword: &str,
) -> Result<()> {
    let (name, line) = lx.expect_token(&format!("a name after {keyword}"))?;
    if name == b"{" || name == b"}" {
        return Err(Error::parse(format!("line {line}: expected a name after {keyword}, got {}", show(name))));
    }
    if joints.len() >= MAX_JOINTS {
        return Err(Error::parse(format!("line {line}: more than {MAX_JOINTS} joints")));
    }
    lx.expect_keyword("{", &format!("after {keyword} name"))?;
    joints.push(BvhJoint {
        name: String::from_utf8_lossy(name).into_owned(),
        parent,
        offset: Vec3::ZERO,
        channels: Vec::new(),
        first_channel: 0,
        end_site: None,
    });
    stack.push(Open::Joint(joints.len() - 1));
    Ok(())
}

/// Reads one frame per non-blank line from `pos` (the rest of the line holding
/// the frame time), requiring exactly `declared` frames of `channels` values.
fn parse_frames(
    text: &[u8],
    mut pos: usize,
    mut line: usize,
    channels: usize,
    declared: usize,
    declared_line: usize,
) -> Result<Vec<f32>> {
    // Reserve no more than the remaining text could hold (>= 2 bytes a value).
    let room = (text.len() - pos) / (2 * channels);
    let mut values = Vec::with_capacity(declared.min(room) * channels);
    let mut frames = 0;
    // The rest of the 'Frame Time:' line must be blank.
    let mut first_line = true;
    while pos < text.len() {
        let end = text[pos..].iter().position(|&b| b == b'\n').map_or(text.len(), |i| pos + i);
        let row = &text[pos..end];
        let before = values.len();
        for tok in row.split(|b| b.is_ascii_whitespace()).filter(|t| !t.is_empty()) {
            if first_line {
                return Err(Error::parse(format!("line {line}: unexpected {} after the frame time", show(tok))));
            }
            if values.len() - before == channels {
                return Err(Error::parse(format!(
                    "line {line}: frame {frames} has more than the {channels} values the hierarchy declares"
                )));
            }
            let v = parse_f32(tok).ok_or_else(|| {
                Error::parse(format!("line {line}: expected a finite number in frame {frames}, got {}", show(tok)))
            })?;
            values.push(v);
        }
        let got = values.len() - before;
        if got > 0 {
            if got < channels {
                return Err(Error::parse(format!(
                    "line {line}: frame {frames} has {got} values, expected {channels}"
                )));
            }
            if frames == declared {
                return Err(Error::parse(format!(
                    "line {line}: more frame data than the {declared} frames declared on line {declared_line}"
                )));
            }
            frames += 1;
        }
        first_line = false;
        pos = end + 1;
        line += 1;
    }
    if frames < declared {
        return Err(Error::parse(format!(
            "line {}: the data ends after {frames} of the {declared} frames declared on line {declared_line}",
            line.saturating_sub(1).max(1)
        )));
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    #[test]
    fn frame_times_snap_to_the_rate_they_round() {
        use super::snap_frame_time;
        assert_eq!(snap_frame_time(0.008333, 6), 1.0 / 120.0);
        assert_eq!(snap_frame_time(0.033333, 6), 1.0 / 30.0);
        assert_eq!(snap_frame_time(0.0333333, 7), 1.0 / 30.0);
        assert!((snap_frame_time(0.033367, 6) - 1001.0 / 30000.0).abs() < 1e-15, "29.97 fps");
        assert_eq!(snap_frame_time(0.0416667, 7), 1.0 / 24.0);
        // Not within rounding and 0.1 % of a common rate: kept.
        assert_eq!(snap_frame_time(0.0083, 4), 0.0083);
        assert_eq!(snap_frame_time(0.033, 3), 0.033);
        assert_eq!(snap_frame_time(0.03, 2), 0.03, "0.03 is 33.3 fps, not 33");
        assert_eq!(snap_frame_time(0.01, 2), 0.01);
        assert_eq!(snap_frame_time(0.0123, 4), 0.0123);
    }

    use super::*;

    const TWO_JOINTS: &str = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n  JOINT Spine\n  {\n    OFFSET 0 10 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n    End Site\n    {\n      OFFSET 0 5 0\n    }\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.0333333\n1 2 3 4 5 6 7 8 9\n-1 -2 -3 -4 -5 -6 -7 -8 -9\n";

    fn err(text: &str) -> String {
        let e = parse_bvh(text.as_bytes()).unwrap_err();
        assert_eq!(e.kind, crate::error::ErrorKind::Parse);
        e.message
    }

    #[test]
    fn parses_hierarchy_and_frames() {
        let b = parse_bvh(TWO_JOINTS.as_bytes()).unwrap();
        assert_eq!(b.joints.len(), 2);
        assert_eq!(b.joints[1].parent, Some(0));
        assert_eq!(b.joints[1].first_channel, 6);
        assert_eq!(b.joints[1].channels, vec![Channel::Zrotation, Channel::Xrotation, Channel::Yrotation]);
        assert_eq!(b.joints[1].end_site, Some(Vec3::new(0.0, 5.0, 0.0)));
        assert_eq!(b.frame_count, 2);
        assert_eq!(b.frame(1)[8], -9.0);
        assert_eq!(b.frame_time, 1.0 / 30.0, "0.0333333 snapped to 30 fps");
        assert_eq!(b.frame_time_written, 0.0333333);
    }

    #[test]
    fn crlf_tabs_exponents_and_blank_lines() {
        let text = TWO_JOINTS
            .replace("\n", "\r\n")
            .replace("  ", "\t")
            .replace("1 2 3", "1e0\t2.0E+00 3")
            .replace("-7 -8 -9", "-7 -8 -9\r\n\r\n");
        let b = parse_bvh(text.as_bytes()).unwrap();
        assert_eq!(&b.frame(0)[..3], &[1.0, 2.0, 3.0]);
        assert_eq!(b.frame_count, 2);
    }

    #[test]
    fn three_channel_root_and_any_order() {
        let text = TWO_JOINTS
            .replace("CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation", "CHANNELS 3 Yrotation Xrotation Zrotation")
            .replace("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 6 Zrotation Yposition Xrotation Xposition Yrotation Zposition")
            .replace("-1 -2 -3 -4 -5 -6 -7 -8 -9", "0 0 0 0 0 0 0 0 0");
        let b = parse_bvh(text.as_bytes()).unwrap();
        assert_eq!(b.joints[0].channels.len(), 3);
        assert_eq!(b.joints[1].first_channel, 3);
        assert_eq!(b.joints[1].channels[1], Channel::Yposition);
    }

    #[test]
    fn malformed_files_name_the_line() {
        assert!(err("ROOT x").starts_with("line 1: expected 'HIERARCHY'"));
        let e = err(&TWO_JOINTS.replace("JOINT Spine\n  {", "JOINT Spine\n  OFFSET"));
        assert!(e.starts_with("line 7: expected '{' after JOINT name, got \"OFFSET\""), "{e}");
        let e = err(&TWO_JOINTS.replace("OFFSET 0 10 0", "OFFSET 0 ten 0"));
        assert!(e.starts_with("line 8: expected an OFFSET number"), "{e}");
        let e = err(&TWO_JOINTS.replace("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation Wrotation"));
        assert!(e.starts_with("line 9: expected a channel name"), "{e}");
        let e = err(&TWO_JOINTS.replace("CHANNELS 3", "CHANNELS 7"));
        assert!(e.starts_with("line 9: expected a channel count"), "{e}");
        let e = err(&TWO_JOINTS.replace("4 5 6 7", "4 5 nan 7"));
        assert!(e.starts_with("line 19: expected a finite number in frame 0, got \"nan\""), "{e}");
        let e = err(&TWO_JOINTS.replace("-8 -9", "-8"));
        assert!(e.starts_with("line 20: frame 1 has 8 values, expected 9"), "{e}");
        let e = err(&TWO_JOINTS.replace("7 8 9", "7 8 9 10"));
        assert!(e.starts_with("line 19: frame 0 has more than the 9 values"), "{e}");
        let e = err(&TWO_JOINTS[..TWO_JOINTS.find("MOTION").unwrap() - 3]);
        assert!(e.contains("unexpected end of file inside joint 'Hips'"), "{e}");
        let e = err(&TWO_JOINTS.replace("Frame Time: 0.0333333", "Frame Time: 0"));
        assert!(e.starts_with("line 18: expected a frame time"), "{e}");
        let e = err(&TWO_JOINTS.replace("Frame Time: 0.0333333", "Frame Time: 0.0333333 5"));
        assert!(e.starts_with("line 18: unexpected \"5\""), "{e}");
    }

    #[test]
    fn hostile_frame_counts_are_refused_without_allocating() {
        let e = err(&TWO_JOINTS.replace("Frames: 2", "Frames: 99999999999999"));
        assert!(e.starts_with("line 17: Frames: 99999999999999 exceeds the limit"), "{e}");
        let e = err(&TWO_JOINTS.replace("Frames: 2", "Frames: 9999999"));
        assert!(e.contains("the data ends after 2 of the 9999999 frames declared on line 17"), "{e}");
        let e = err(&TWO_JOINTS.replace("Frames: 2", "Frames: 1"));
        assert!(e.starts_with("line 20: more frame data than the 1 frames declared on line 17"), "{e}");
        let e = err(&TWO_JOINTS.replace("Frames: 2", "Frames: -2"));
        assert!(e.starts_with("line 17: expected a frame count"), "{e}");
    }

    #[test]
    fn deep_or_huge_hierarchies_are_refused() {
        let mut text = String::from("HIERARCHY\nROOT r {\nCHANNELS 3 Xrotation Yrotation Zrotation\n");
        for i in 0..2000 {
            text.push_str(&format!("JOINT j{i} {{\n"));
        }
        assert!(err(&text).contains("more than 1024 joints"));
        // Arbitrary bytes never panic.
        for seed in 0..200u32 {
            let mut bytes = TWO_JOINTS.as_bytes().to_vec();
            let i = (seed as usize * 7919) % bytes.len();
            bytes[i] = (seed * 31 % 256) as u8;
            bytes.truncate(bytes.len() - (seed as usize % 50));
            let _ = parse_bvh(&bytes);
        }
    }
}
