//! Critically damped springs with Cinemachine's meaning of damping: the time
//! a step takes to fall to 1 % residual. Integrated exactly, so the result
//! does not depend on the step size (no jitter at uneven frame times).

use glam::Vec3;

/// ωτ at which a critically damped step response, (1 + ωt)·e^(−ωt), is 0.01.
const OMEGA_TAU_1PCT: f32 = 6.638_352;

/// Angular frequency ω of a critically damped spring that settles to 1 % in `damping_s`.
pub fn omega_for_damping(damping_s: f32) -> f32 {
    OMEGA_TAU_1PCT / damping_s.max(1e-4)
}

/// One exact step of x'' = −ω²(x − target) − 2ω x' over `dt`, for scalars or vectors.
pub fn step<T>(x: T, v: T, target: T, omega: f32, dt: f32) -> (T, T)
where
    T: Copy + std::ops::Sub<Output = T> + std::ops::Add<Output = T> + std::ops::Mul<f32, Output = T>,
{
    let e = (-omega * dt).exp();
    let d = x - target;
    let j = v + d * omega;
    let x1 = target + (d + j * dt) * e;
    let v1 = (v - j * (omega * dt)) * e;
    (x1, v1)
}

#[derive(Clone, Copy, Debug)]
pub struct Spring3 {
    pub position: Vec3,
    pub velocity: Vec3,
}

impl Spring3 {
    pub fn at(position: Vec3) -> Self {
        Spring3 { position, velocity: Vec3::ZERO }
    }
    pub fn update(&mut self, target: Vec3, omega: f32, dt: f32) -> Vec3 {
        (self.position, self.velocity) = step(self.position, self.velocity, target, omega, dt);
        self.position
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settles_to_one_percent_in_the_damping_time() {
        let omega = omega_for_damping(0.5);
        let (mut x, mut v) = (1.0f32, 0.0f32);
        let mut t = 0.0;
        while t < 0.5 - 1e-6 {
            (x, v) = step(x, v, 0.0, omega, 1.0 / 60.0);
            t += 1.0 / 60.0;
        }
        assert!((x - 0.01).abs() < 1e-3, "{x}");
    }

    #[test]
    fn step_size_does_not_change_the_result() {
        let omega = omega_for_damping(0.3);
        let run = |n: usize| {
            let (mut x, mut v) = (0.0f32, 0.0f32);
            for _ in 0..n {
                (x, v) = step(x, v, 1.0, omega, 1.0 / n as f32);
            }
            x
        };
        assert!((run(24) - run(144)).abs() < 1e-5);
    }
}
