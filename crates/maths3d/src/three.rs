//! The bridge to three.js, which draws in a right-handed frame (x right, y up, z toward the
//! viewer). The course's left-handed point (x, y, z) is drawn at three.js's (x, y, −z): the
//! change of frame is `S = diag(1, 1, −1)`, and a rotation R of the course becomes `S R S`.

use glam::{DMat3, DQuat};

/// A course quaternion as three.js's `[x, y, z, w]`: `S R S` is the rotation whose quaternion
/// is `(−x, −y, z, w)`.
///
/// ```
/// use maths3d::three::to_three_quaternion;
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// // heading +90° (course) is −90° about three.js's y: its forward (0, 0, −1) turns to +x
/// assert_eq!(to_three_quaternion(glam::DQuat::from_xyzw(0.0, s, 0.0, s)), [-0.0, -s, 0.0, s]);
/// ```
pub fn to_three_quaternion(q: DQuat) -> [f64; 4] {
    [-q.x, -q.y, q.z, q.w]
}

/// A course rotation as the 16 `elements` of a three.js `Matrix4` (column-major, column
/// vectors, no translation): the upper 3×3 block is `S R S`.
///
/// ```
/// use maths3d::three::{to_three_matrix, to_three_quaternion};
/// let q = glam::DQuat::from_euler(glam::EulerRot::YXZ, 0.3, 0.4, 0.5);
/// let e = to_three_matrix(glam::DMat3::from_quat(q));
/// // the matrix twin agrees with the quaternion: same three.js rotation
/// let [x, y, z, w] = to_three_quaternion(q);
/// let m = glam::DMat3::from_quat(glam::DQuat::from_xyzw(x, y, z, w));
/// assert!((e[0] - m.x_axis.x).abs() < 1e-15 && (e[9] - m.z_axis.y).abs() < 1e-15);
/// ```
pub fn to_three_matrix(r: DMat3) -> [f64; 16] {
    let s = |i: usize| if i == 2 { -1.0 } else { 1.0 };
    let mut e = [0.0; 16];
    for c in 0..3 {
        for row in 0..3 {
            e[c * 4 + row] = s(row) * r.col(c)[row] * s(c);
        }
    }
    e[15] = 1.0;
    e
}
