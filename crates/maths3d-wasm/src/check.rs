//! Checks the preconditions of the core at the boundary. A violation throws a JS `Error` whose
//! French message names the function, the argument and the reason, e.g.
//! `quatMultiply : « a » doit contenir 4 nombres [w, x, y, z], il en contient 3.`
//!
//! Rust reports the reason as a [`Code`] and up to two numbers; `js/errors.js` writes the
//! sentence and throws it. The `.wasm` thus carries no message text and no formatting code.
//! A throw skips Rust's destructors, so the few bytes of a rejected argument are not
//! reclaimed; only bad input takes that path.

use glam::{DMat3, DQuat, DVec3};
use maths3d::error::{MathError, ROTATION_TOLERANCE};
use maths3d::{matrix, quaternion};

#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(module = "/js/errors.js")]
extern "C" {
    fn fail(func: &str, arg: &str, code: u32, a: f64, b: f64, detail: &str);
}

/// The reasons, as `js/errors.js` numbers them.
#[derive(Clone, Copy)]
#[repr(u32)]
pub enum Code {
    NotFinite = 1,
    WrongLength = 2,
    NonFiniteEntry = 3,
    ZeroQuaternion = 4,
    ZeroVector = 5,
    ZeroMatrix = 6,
    Reflection = 7,
    NotOrthonormal = 8,
    NotMultiple = 9,
    ZeroQuaternionInGroup = 10,
    NotIntegerInRange = 11,
    CountMismatch = 12,
    OutLength = 13,
    ParallelRows = 14,
    ExpOverflow = 15,
    Parse = 16,
    LengthNotMultiple = 17,
    OpenRange = 18,
}

/// The function being called, for the messages.
#[derive(Clone, Copy)]
pub struct Call(pub &'static str);

impl Call {
    /// Throws the French error `fn : « arg » <reason>.`
    #[cold]
    #[inline(never)]
    pub fn fail(self, arg: &str, code: Code, a: f64, b: f64, detail: &str) -> ! {
        #[cfg(target_arch = "wasm32")]
        {
            fail(self.0, arg, code as u32, a, b, detail);
            core::arch::wasm32::unreachable()
        }
        #[cfg(not(target_arch = "wasm32"))]
        panic!(
            "{}: {arg}: error {} ({a}, {b}, {detail})",
            self.0, code as u32
        )
    }

    /// Throws the French error for a violated precondition of the core.
    #[cold]
    #[inline(never)]
    pub fn math(self, arg: &str, e: MathError) -> ! {
        match e {
            MathError::ZeroQuaternion => self.fail(arg, Code::ZeroQuaternion, 0.0, 0.0, ""),
            MathError::ZeroVector => self.fail(arg, Code::ZeroVector, 0.0, 0.0, ""),
            MathError::ZeroMatrix => self.fail(arg, Code::ZeroMatrix, 0.0, 0.0, ""),
            MathError::Reflection { determinant } => {
                self.fail(arg, Code::Reflection, determinant, 0.0, "")
            }
            MathError::NotOrthonormal { error } => {
                self.fail(arg, Code::NotOrthonormal, error, ROTATION_TOLERANCE, "")
            }
        }
    }

    /// A finite number.
    #[inline(never)]
    pub fn num(self, arg: &str, x: f64) -> f64 {
        if !x.is_finite() {
            self.fail(arg, Code::NotFinite, x, 0.0, "");
        }
        x
    }

    /// Every entry finite.
    #[inline(never)]
    fn finite(self, arg: &str, a: &[f64]) {
        if let Some(i) = a.iter().position(|x| !x.is_finite()) {
            self.fail(arg, Code::NonFiniteEntry, i as f64, a[i], "");
        }
    }

    /// Exactly N finite numbers, laid out as `layout` says (for the message).
    #[inline(never)]
    pub fn array<const N: usize>(self, arg: &str, a: &[f64], layout: &str) -> [f64; N] {
        if a.len() != N {
            self.fail(arg, Code::WrongLength, N as f64, a.len() as f64, layout);
        }
        self.finite(arg, a);
        let mut out = [0.0; N];
        out.copy_from_slice(a);
        out
    }

    pub fn vec3(self, arg: &str, a: &[f64]) -> DVec3 {
        DVec3::from_array(self.array::<3>(arg, a, "[x, y, z]"))
    }

    /// A non-zero vector.
    #[inline(never)]
    pub fn direction(self, arg: &str, a: &[f64]) -> DVec3 {
        let v = self.vec3(arg, a);
        if v.length_squared() == 0.0 {
            self.math(arg, MathError::ZeroVector);
        }
        v
    }

    /// Any quaternion `[w, x, y, z]` of finite numbers.
    pub fn quat(self, arg: &str, a: &[f64]) -> DQuat {
        quaternion::from_wxyz(self.array::<4>(arg, a, "[w, x, y, z]"))
    }

    /// A quaternion that stands for a rotation: non-zero (it is normalized where used).
    #[inline(never)]
    pub fn rotation_quat(self, arg: &str, a: &[f64]) -> DQuat {
        let q = self.quat(arg, a);
        if let Err(e) = quaternion::check_nonzero(q) {
            self.math(arg, e);
        }
        q
    }

    /// Any 3×3 matrix of finite numbers: the course's M row-major, as glam's R.
    #[inline(never)]
    pub fn matrix(self, arg: &str, a: &[f64]) -> DMat3 {
        matrix::from_row_major(self.array::<9>(
            arg,
            a,
            "[m11, m12, m13, m21, …, m33] (ligne par ligne)",
        ))
    }

    /// A rotation matrix.
    #[inline(never)]
    pub fn rotation_matrix(self, arg: &str, a: &[f64]) -> DMat3 {
        let r = self.matrix(arg, a);
        if let Err(e) = matrix::check_rotation(r) {
            self.math(arg, e);
        }
        r
    }

    /// A flat array of groups of `k` finite numbers; returns the number of groups.
    #[inline(never)]
    pub fn groups(self, arg: &str, a: &[f64], k: usize, layout: &str) -> usize {
        if a.len() % k != 0 {
            self.fail(arg, Code::NotMultiple, k as f64, a.len() as f64, layout);
        }
        self.finite(arg, a);
        a.len() / k
    }

    /// Groups of 4 that are all non-zero quaternions.
    #[inline(never)]
    pub fn rotation_quats(self, arg: &str, a: &[f64]) -> usize {
        let n = self.groups(arg, a, 4, "[w, x, y, z]");
        if let Some(i) = a.chunks_exact(4).position(|q| q.iter().all(|&x| x == 0.0)) {
            self.fail(arg, Code::ZeroQuaternionInGroup, i as f64, 0.0, "");
        }
        n
    }

    /// A whole number between `min` and `max`.
    #[inline(never)]
    pub fn count(self, arg: &str, n: f64, min: u32, max: u32) -> u32 {
        let n = self.num(arg, n);
        if n.fract() != 0.0 || n < min as f64 || n > max as f64 {
            self.fail(arg, Code::NotIntegerInRange, min as f64, max as f64, "");
        }
        n as u32
    }

    /// An output buffer of exactly `expected` numbers.
    #[inline(never)]
    pub fn out_length(self, arg: &str, actual: usize, expected: usize) {
        if actual != expected {
            self.fail(arg, Code::OutLength, expected as f64, actual as f64, "");
        }
    }
}

/// A fixed-size result as the `Float64Array` wasm-bindgen returns (one copy of this code per
/// size, not one per export).
#[inline(never)]
pub fn out<const N: usize>(a: [f64; N]) -> Vec<f64> {
    a.to_vec()
}
