//! Camera intrinsics like Unity's physical camera: focal length and sensor in
//! millimetres, output resolution in pixels, and a gate fit that decides which
//! part of the sensor the image covers when the two aspect ratios differ.

use crate::error::{Error, Result};

/// Unity's `Camera.GateFitMode`, less `None` (which stretches pixels).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum GateFit {
    /// The image spans the sensor's height; width follows the resolution's aspect.
    Vertical = 0,
    /// The image spans the sensor's width; height follows (Unity's default).
    Horizontal = 1,
    /// The image fits inside the sensor (crops whichever side is longer).
    Fill = 2,
    /// The sensor fits inside the image (shows more than the sensor).
    Overscan = 3,
}

impl GateFit {
    pub fn from_u32(v: u32) -> Option<GateFit> {
        [GateFit::Vertical, GateFit::Horizontal, GateFit::Fill, GateFit::Overscan]
            .get(v as usize)
            .copied()
    }
    pub fn name(self) -> &'static str {
        ["vertical", "horizontal", "fill", "overscan"][self as usize]
    }
    pub fn from_name(s: &str) -> Option<GateFit> {
        (0..4).map(|i| GateFit::from_u32(i).unwrap()).find(|g| g.name() == s)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Intrinsics {
    pub focal_length_mm: f32,
    pub sensor_width_mm: f32,
    pub sensor_height_mm: f32,
    pub width_px: u32,
    pub height_px: u32,
    pub gate_fit: GateFit,
    /// Points closer than this along the optical axis count as off-frame (Unity's near clip).
    pub near_clip_m: f32,
}

impl Default for Intrinsics {
    /// A 35 mm lens on a 36×24 mm full-frame sensor rendering 1920×1080, horizontal fit.
    fn default() -> Self {
        Intrinsics {
            focal_length_mm: 35.0,
            sensor_width_mm: 36.0,
            sensor_height_mm: 24.0,
            width_px: 1920,
            height_px: 1080,
            gate_fit: GateFit::Horizontal,
            near_clip_m: 0.1,
        }
    }
}

/// Largest accepted resolution side, so pixel maths stays exact in f32.
pub const MAX_RESOLUTION_PX: u32 = 16384;

impl Intrinsics {
    pub fn validate(&self) -> Result<()> {
        let positive = |v: f32, what: &str| -> Result<()> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(Error::invalid(format!("intrinsics.{what} is {v}; expected a finite number > 0")))
            }
        };
        positive(self.focal_length_mm, "focal_length_mm")?;
        positive(self.sensor_width_mm, "sensor_width_mm")?;
        positive(self.sensor_height_mm, "sensor_height_mm")?;
        positive(self.near_clip_m, "near_clip_m")?;
        for (v, what) in [(self.width_px, "width_px"), (self.height_px, "height_px")] {
            if v == 0 || v > MAX_RESOLUTION_PX {
                return Err(Error::invalid(format!(
                    "intrinsics.{what} is {v}; expected 1..={MAX_RESOLUTION_PX}"
                )));
            }
        }
        // Each value can be in range while their ratio is not (a subnormal sensor, a focal
        // length of 1e-40 mm): the projection would divide by zero or overflow.
        let (v, h, f) = (self.vertical_fov_deg(), self.horizontal_fov_deg(), self.focal_length_px());
        let open = |a: f32| a > 0.0 && a < 180.0;
        if !(open(v) && open(h) && f.is_finite() && f > 0.0) {
            return Err(Error::invalid(format!(
                "intrinsics: focal_length_mm {} on a {} x {} mm sensor gives a field of view of {v} x {h} degrees (focal length {f} px); expected both strictly between 0 and 180",
                self.focal_length_mm, self.sensor_width_mm, self.sensor_height_mm
            )));
        }
        Ok(())
    }

    pub fn aspect(&self) -> f32 {
        self.width_px as f32 / self.height_px as f32
    }

    /// The part of the sensor (mm, width × height) the image covers after the gate fit.
    pub fn image_gate_mm(&self) -> (f32, f32) {
        let sensor_aspect = self.sensor_width_mm / self.sensor_height_mm;
        let fit_width = match self.gate_fit {
            GateFit::Horizontal => true,
            GateFit::Vertical => false,
            GateFit::Fill => self.aspect() >= sensor_aspect,
            GateFit::Overscan => self.aspect() < sensor_aspect,
        };
        if fit_width {
            (self.sensor_width_mm, self.sensor_width_mm / self.aspect())
        } else {
            (self.sensor_height_mm * self.aspect(), self.sensor_height_mm)
        }
    }

    /// Focal length in pixels (square pixels, so one value serves both axes).
    pub fn focal_length_px(&self) -> f32 {
        self.focal_length_mm * self.width_px as f32 / self.image_gate_mm().0
    }

    /// Vertical field of view in degrees, as Unity's `Camera.fieldOfView` reports it.
    pub fn vertical_fov_deg(&self) -> f32 {
        2.0 * (self.image_gate_mm().1 / (2.0 * self.focal_length_mm)).atan().to_degrees()
    }

    pub fn horizontal_fov_deg(&self) -> f32 {
        2.0 * (self.image_gate_mm().0 / (2.0 * self.focal_length_mm)).atan().to_degrees()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_fov_matches_unity_physical_camera() {
        // Unity: 35 mm on 36×24, 16:9, horizontal fit → gate 36×20.25 → vFOV 32.27°.
        let i = Intrinsics::default();
        assert!((i.image_gate_mm().1 - 20.25).abs() < 1e-4);
        assert!((i.vertical_fov_deg() - 32.27).abs() < 0.01, "{}", i.vertical_fov_deg());
    }

    #[test]
    fn gate_fits() {
        let mut i = Intrinsics { gate_fit: GateFit::Vertical, ..Default::default() };
        assert_eq!(i.image_gate_mm().1, 24.0);
        i.gate_fit = GateFit::Fill; // 16:9 is wider than 3:2, so fill spans the width
        assert_eq!(i.image_gate_mm().0, 36.0);
        i.gate_fit = GateFit::Overscan;
        assert_eq!(i.image_gate_mm().1, 24.0);
    }

    #[test]
    fn validation_names_the_field() {
        let i = Intrinsics { focal_length_mm: 0.0, ..Default::default() };
        assert!(i.validate().unwrap_err().message.contains("focal_length_mm"));
        let i = Intrinsics { height_px: 0, ..Default::default() };
        assert!(i.validate().unwrap_err().message.contains("height_px"));
    }
}
