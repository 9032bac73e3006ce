//! Batch forms over flat slices, so that a widget crosses the wasm boundary a few times per
//! frame, never once per element. Quaternions are `[w, x, y, z]` groups of 4, Euler triples
//! `[h, p, b]` and vectors `[x, y, z]` groups of 3, as across the wasm boundary.
//!
//! Preconditions (checked by the wasm layer): lengths are whole multiples of the group size
//! and agree with each other; quaternions that must be rotations are non-zero.

use crate::conversions::hpb_with;
use crate::euler::Euler;
use crate::interpolation::{nlerp_unit, Arc};
use crate::quaternion::{from_wxyz, normalize, to_wxyz};
use crate::three::to_three_quaternion;
use crate::trig::sin_cos_inline;
use glam::{DQuat, DVec3};

#[inline]
fn read_quat(s: &[f64]) -> DQuat {
    from_wxyz([s[0], s[1], s[2], s[3]])
}

#[inline]
fn write_quat(q: DQuat, out: &mut [f64]) {
    out.copy_from_slice(&to_wxyz(q));
}

/// `out[i] = a[i] · b[i]` (Hamilton product), for every group of 4.
///
/// ```
/// let (a, b) = ([0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]); // i and j
/// let mut out = [0.0; 4];
/// maths3d::batch::quat_multiply(&a, &b, &mut out);
/// assert_eq!(out, [0.0, 0.0, 0.0, 1.0]); // i·j = k
/// ```
#[inline(never)] // one copy, shared by the copying and the zero-copy exports
pub fn quat_multiply(a: &[f64], b: &[f64], out: &mut [f64]) {
    for ((qa, qb), o) in a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .zip(out.chunks_exact_mut(4))
    {
        write_quat(read_quat(qa) * read_quat(qb), o);
    }
}

/// `out[i] = h·p·b` of every Euler triple (radians).
///
/// ```
/// let mut out = [0.0; 4];
/// maths3d::batch::euler_to_quaternion_many(&[std::f64::consts::PI, 0.0, 0.0], &mut out);
/// assert!((out[2] - 1.0).abs() < 1e-15); // heading 180° is [0 (0 1 0)]
/// ```
#[inline(never)] // one copy, shared by the copying and the zero-copy exports
pub fn euler_to_quaternion_many(eulers: &[f64], out: &mut [f64]) {
    for (e, o) in eulers.chunks_exact(3).zip(out.chunks_exact_mut(4)) {
        write_quat(hpb_with(Euler::new(e[0], e[1], e[2]), sin_cos_inline), o);
    }
}

/// `n = out.len() / 4` samples along one arc, at `t = i / (n − 1)` (t = 0 when n = 1).
/// Slerp samples, the short way unless `long_way`; or, when `normalized`, nlerp samples: each
/// one is the scalar [`nlerp`](crate::interpolation::nlerp)`(q0, q1, t)` (bit for bit), the
/// short way whatever `long_way` says (nlerp has no long way in the course), the same path as
/// slerp at a speed that is not constant. The arc (its ends normalized, the sign of q1 chosen)
/// is set up once, so each slerp sample costs one sine and cosine, each nlerp sample a weighted
/// sum and a normalization. One export for both modes, so that the page
/// can time them side by side over the same samples (and the .wasm keeps within its budget).
///
/// ```
/// use glam::DQuat;
/// let mut out = [0.0; 12];
/// let q1 = DQuat::from_rotation_y(1.0);
/// maths3d::batch::slerp_samples(DQuat::IDENTITY, q1, false, false, &mut out);
/// assert!((out[4] - 0.25f64.cos()).abs() < 1e-15); // the middle one: half of 1 rad
/// let mut lin = [0.0; 12];
/// maths3d::batch::slerp_samples(DQuat::IDENTITY, q1, false, true, &mut lin);
/// assert!((lin[4] - out[4]).abs() < 1e-15); // nlerp and slerp agree at the middle
/// ```
#[inline(never)] // one copy, shared by the copying and the zero-copy exports
pub fn slerp_samples(q0: DQuat, q1: DQuat, long_way: bool, normalized: bool, out: &mut [f64]) {
    // nlerp has no long way: its arc is the short one (both ends unit, q1's sign chosen)
    let arc = Arc::new(q0, q1, long_way && !normalized);
    let n = out.len() / 4;
    let dt = if n > 1 { 1.0 / (n - 1) as f64 } else { 0.0 };
    for (i, o) in out.chunks_exact_mut(4).enumerate() {
        let t = i as f64 * dt;
        let q = if normalized {
            nlerp_unit(arc.q0, arc.q1, t)
        } else {
            arc.at(t)
        };
        write_quat(q, o);
    }
}

/// `out[i] = v` rotated by `quats[i]` (`q [0 v] q⁻¹`), for every quaternion.
///
/// ```
/// let mut out = [0.0; 3];
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// maths3d::batch::rotate_vector_by_each(&[s, 0.0, s, 0.0], glam::DVec3::Z, &mut out);
/// assert!((out[0] - 1.0).abs() < 1e-15); // heading 90°: forward becomes right
/// ```
#[inline(never)] // one copy, shared by the copying and the zero-copy exports
pub fn rotate_vector_by_each(quats: &[f64], v: DVec3, out: &mut [f64]) {
    for (q, o) in quats.chunks_exact(4).zip(out.chunks_exact_mut(3)) {
        let r = normalize(read_quat(q)) * v;
        o.copy_from_slice(&r.to_array());
    }
}

/// [`to_three_quaternion`] of every quaternion: `[w, x, y, z]` → three.js's `[−x, −y, z, w]`.
///
/// ```
/// let mut out = [0.0; 4];
/// maths3d::batch::to_three_many(&[0.5, 0.1, 0.2, 0.3], &mut out);
/// assert_eq!(out, [-0.1, -0.2, 0.3, 0.5]);
/// ```
#[inline(never)] // one copy, shared by the copying and the zero-copy exports
pub fn to_three_many(quats: &[f64], out: &mut [f64]) {
    for (q, o) in quats.chunks_exact(4).zip(out.chunks_exact_mut(4)) {
        o.copy_from_slice(&to_three_quaternion(read_quat(q)));
    }
}
