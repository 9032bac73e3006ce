//! Euler angles in the other conventions: the twelve Tait–Bryan orders (six intrinsic, six
//! extrinsic), read in the course's frame or in another library's frame.
//!
//! One routine serves them all: the rotation's quaternion is relabelled (a signed permutation
//! of x, y, z) until the asked order becomes the course's own order y, x, z, and the course's
//! direct, pole-accurate extraction [`crate::conversions::quaternion_to_euler`] is reused.
//! Relabelling the axes by a permutation σ maps a rotation of angle α about axis i to a
//! rotation of angle `det(σ)·α` about axis σ(i) (an odd permutation is a reflection and
//! reverses the sense of every angle); it preserves products, so
//! `q_i(α) q_j(β) q_k(γ)` becomes `q_y(sα) q_x(sβ) q_z(sγ)` with `s = det(σ)`.

use crate::conversions::quaternion_to_euler;
use glam::DQuat;

/// The frame the angles are read in, as the signed permutation that takes the course's
/// coordinates (left-handed, x right, y up, z forward) to that frame's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frame {
    /// The course's own frame (also Unity's: left-handed, y up, z forward).
    Course,
    /// Right-handed, y up, z toward the viewer (three.js, Bevy with glam): the course's
    /// (x, y, z) is at (x, y, −z).
    YUpRight,
    /// Right-handed, z up, y forward (Blender): the course's (x, y, z) is at (x, z, y).
    ZUpRight,
}

/// A Tait–Bryan order: the three distinct axes (0 = x, 1 = y, 2 = z) in the order they are
/// applied, about the moving axes (intrinsic, as three.js's order strings and glam's `XYZ`…)
/// or about the fixed axes (extrinsic, as glam's `…Ex` forms, Blender's modes and Unity).
/// Extrinsic i, j, k is intrinsic k, j, i with the angles in reverse.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Order {
    pub axes: [usize; 3],
    pub extrinsic: bool,
}

/// The rotation matrix of `angles` in `order`, in `frame`, is the rotation `q` of the course
/// (left-handed frame): the three angles, radians, the i-th about the i-th axis of the order.
/// The middle angle is in [−π/2, π/2], the others in [−π, π]; at the pole (middle angle ±π/2)
/// the angle applied last in the intrinsic reading is 0. Accurate at and near the poles: the
/// rotation rebuilt from the angles matches q to about 10⁻¹⁵. Precondition: q ≠ 0, and
/// `order.axes` a permutation of 0, 1, 2.
///
/// ```
/// use maths3d::orders::{quaternion_to_euler_order, Frame, Order};
/// use glam::{DQuat, EulerRot};
/// let q = DQuat::from_euler(EulerRot::YXZ, 0.3, -0.4, 0.5); // the course's (h, p, b)
/// // in the course's frame, intrinsic y, x, z is (h, p, b) itself
/// let a = quaternion_to_euler_order(q, Frame::Course, Order { axes: [1, 0, 2], extrinsic: false });
/// for (x, y) in a.iter().zip([0.3, -0.4, 0.5]) { assert!((x - y).abs() < 1e-15); }
/// // three.js's 'YXZ' sees (x, y, z) = (−p, −h, b), here listed in the order y, x, z
/// let t = quaternion_to_euler_order(q, Frame::YUpRight, Order { axes: [1, 0, 2], extrinsic: false });
/// for (x, y) in t.iter().zip([-0.3, 0.4, 0.5]) { assert!((x - y).abs() < 1e-15); }
/// ```
pub fn quaternion_to_euler_order(q: DQuat, frame: Frame, order: Order) -> [f64; 3] {
    // the frame: v ↦ det(P)·P v for the quaternion's vector part (both frames are reflections)
    let v = match frame {
        Frame::Course => [q.x, q.y, q.z],
        Frame::YUpRight => [-q.x, -q.y, q.z],
        Frame::ZUpRight => [-q.x, -q.z, -q.y],
    };
    let [i, j, k] = if order.extrinsic {
        let [a, b, c] = order.axes;
        [c, b, a]
    } else {
        order.axes
    };
    // σ sends i → y, j → x, k → z; it is odd exactly when (i, j, k) is even
    let s = if (j + 3 - i) % 3 == 1 { -1.0 } else { 1.0 };
    let mut u = [0.0; 3];
    u[1] = s * v[i];
    u[0] = s * v[j];
    u[2] = s * v[k];
    let e = quaternion_to_euler(DQuat::from_xyzw(u[0], u[1], u[2], q.w));
    let a = [s * e.h, s * e.p, s * e.b];
    if order.extrinsic {
        [a[2], a[1], a[0]]
    } else {
        a
    }
}
