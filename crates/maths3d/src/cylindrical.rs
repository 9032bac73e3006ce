//! Cylindrical coordinates (r, θ, z): polar coordinates in the xy plane plus a height z along
//! the vertical axis (z up, right-handed, as in the course's figure).

use crate::polar::{self, Polar};
use glam::{DVec2, DVec3};

/// A point in cylindrical coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylindrical {
    pub r: f64,
    pub theta: f64,
    pub z: f64,
}

/// Cylindrical → Cartesian: `x = r cos θ`, `y = r sin θ`, `z = z`.
///
/// ```
/// use maths3d::cylindrical::{to_cartesian, Cylindrical};
/// let v = to_cartesian(Cylindrical { r: 2.0, theta: 0.0, z: 5.0 });
/// assert_eq!(v.to_array(), [2.0, 0.0, 5.0]);
/// ```
pub fn to_cartesian(c: Cylindrical) -> DVec3 {
    let xy = polar::to_cartesian(Polar::new(c.r, c.theta));
    DVec3::new(xy.x, xy.y, c.z)
}

/// Cartesian → canonical cylindrical: (r, θ) canonical polar of (x, y), z unchanged.
///
/// ```
/// use maths3d::cylindrical::{from_cartesian, to_cartesian};
/// use glam::DVec3;
/// let v = DVec3::new(0.0, -3.0, 1.5);
/// let c = from_cartesian(v);
/// assert_eq!(c.r, 3.0);
/// assert!(to_cartesian(c).distance(v) < 1e-15);
/// ```
pub fn from_cartesian(v: DVec3) -> Cylindrical {
    let p = polar::from_cartesian(DVec2::new(v.x, v.y));
    Cylindrical {
        r: p.r,
        theta: p.theta,
        z: v.z,
    }
}
