//! Angles, polar, cylindrical and spherical coordinates.

use crate::check::{out, Call, Code};
use glam::{DVec2, DVec3};
use maths3d::angles;
use maths3d::cylindrical::{self, Cylindrical};
use maths3d::polar::{self, Polar};
use maths3d::spherical::{self, Spherical, SphericalHp};
use wasm_bindgen::prelude::*;

/// The course's atan2: result in (−π, π], atan2(0, 0) = 0, atan2(−0, −1) = +π.
#[wasm_bindgen(js_name = atan2)]
pub fn atan2(y: f64, x: f64) -> f64 {
    let c = Call("atan2");
    angles::atan2(c.num("y", y), c.num("x", x))
}

/// `a − 2π⌊(a + π)/2π⌋`, in (−π, π].
#[wasm_bindgen(js_name = wrapPi)]
pub fn wrap_pi(a: f64) -> f64 {
    angles::wrap_pi(Call("wrapPi").num("a", a))
}

/// Radians → degrees.
#[wasm_bindgen(js_name = degrees)]
pub fn degrees(rad: f64) -> f64 {
    angles::degrees(Call("degrees").num("rad", rad))
}

/// Degrees → radians.
#[wasm_bindgen(js_name = radians)]
pub fn radians(deg: f64) -> f64 {
    angles::radians(Call("radians").num("deg", deg))
}

/// (r, θ) → [x, y].
#[wasm_bindgen(js_name = polarToCartesian)]
pub fn polar_to_cartesian(r: f64, theta: f64) -> Vec<f64> {
    let c = Call("polarToCartesian");
    let p = Polar::new(c.num("r", r), c.num("θ", theta));
    out(polar::to_cartesian(p).to_array())
}

/// (x, y) → canonical [r, θ].
#[wasm_bindgen(js_name = cartesianToPolar)]
pub fn cartesian_to_polar(x: f64, y: f64) -> Vec<f64> {
    let c = Call("cartesianToPolar");
    let p = polar::from_cartesian(DVec2::new(c.num("x", x), c.num("y", y)));
    out([p.r, p.theta])
}

/// (r, θ) → canonical [r, θ].
#[wasm_bindgen(js_name = canonicalPolar)]
pub fn canonical_polar(r: f64, theta: f64) -> Vec<f64> {
    let c = Call("canonicalPolar");
    let p = polar::canonical(Polar::new(c.num("r", r), c.num("θ", theta)));
    out([p.r, p.theta])
}

/// The k-th alias ((−1)ᵏ r, θ + kπ).
#[wasm_bindgen(js_name = polarAlias)]
pub fn polar_alias(r: f64, theta: f64, k: f64) -> Vec<f64> {
    let c = Call("polarAlias");
    let k = c.num("k", k);
    if k.fract() != 0.0 || k.abs() > 1e6 {
        c.fail("k", Code::NotIntegerInRange, -1e6, 1e6, "");
    }
    let p = polar::alias(Polar::new(c.num("r", r), c.num("θ", theta)), k as i64);
    out([p.r, p.theta])
}

/// (r, θ, z) → [x, y, z].
#[wasm_bindgen(js_name = cylindricalToCartesian)]
pub fn cylindrical_to_cartesian(r: f64, theta: f64, z: f64) -> Vec<f64> {
    let c = Call("cylindricalToCartesian");
    let cy = Cylindrical {
        r: c.num("r", r),
        theta: c.num("θ", theta),
        z: c.num("z", z),
    };
    out(cylindrical::to_cartesian(cy).to_array())
}

/// (x, y, z) → canonical [r, θ, z].
#[wasm_bindgen(js_name = cartesianToCylindrical)]
pub fn cartesian_to_cylindrical(x: f64, y: f64, z: f64) -> Vec<f64> {
    let c = Call("cartesianToCylindrical");
    let v = DVec3::new(c.num("x", x), c.num("y", y), c.num("z", z));
    let cy = cylindrical::from_cartesian(v);
    out([cy.r, cy.theta, cy.z])
}

/// Math convention (right-handed, z up): (r, θ, φ) → [x, y, z].
#[wasm_bindgen(js_name = sphericalToCartesian)]
pub fn spherical_to_cartesian(r: f64, theta: f64, phi: f64) -> Vec<f64> {
    let c = Call("sphericalToCartesian");
    let s = Spherical {
        r: c.num("r", r),
        theta: c.num("θ", theta),
        phi: c.num("φ", phi),
    };
    out(spherical::to_cartesian(s).to_array())
}

/// Math convention: (x, y, z) → canonical [r, θ, φ], φ ∈ [0, π].
#[wasm_bindgen(js_name = cartesianToSpherical)]
pub fn cartesian_to_spherical(x: f64, y: f64, z: f64) -> Vec<f64> {
    let c = Call("cartesianToSpherical");
    let v = DVec3::new(c.num("x", x), c.num("y", y), c.num("z", z));
    let s = spherical::from_cartesian(v);
    out([s.r, s.theta, s.phi])
}

/// Math convention: canonical [r, θ, φ] of the same point.
#[wasm_bindgen(js_name = canonicalSpherical)]
pub fn canonical_spherical(r: f64, theta: f64, phi: f64) -> Vec<f64> {
    let c = Call("canonicalSpherical");
    let s = spherical::canonical(Spherical {
        r: c.num("r", r),
        theta: c.num("θ", theta),
        phi: c.num("φ", phi),
    });
    out([s.r, s.theta, s.phi])
}

/// (r, h, p) checked finite.
pub(crate) fn hp(c: Call, r: f64, h: f64, p: f64) -> SphericalHp {
    SphericalHp {
        r: c.num("r", r),
        h: c.num("h", h),
        p: c.num("p", p),
    }
}

/// Game convention (left-handed, y up): (r, h, p) → [x, y, z] with x = r cos p sin h,
/// y = −r sin p, z = r cos p cos h.
#[wasm_bindgen(js_name = sphericalHpToCartesian)]
pub fn spherical_hp_to_cartesian(r: f64, h: f64, p: f64) -> Vec<f64> {
    let s = hp(Call("sphericalHpToCartesian"), r, h, p);
    out(spherical::hp_to_cartesian(s).to_array())
}

/// Game convention: (x, y, z) → canonical [r, h, p].
#[wasm_bindgen(js_name = cartesianToSphericalHp)]
pub fn cartesian_to_spherical_hp(x: f64, y: f64, z: f64) -> Vec<f64> {
    let c = Call("cartesianToSphericalHp");
    let v = DVec3::new(c.num("x", x), c.num("y", y), c.num("z", z));
    let s = spherical::cartesian_to_hp(v);
    out([s.r, s.h, s.p])
}

/// Game convention: canonical [r, h, p] of the same point.
#[wasm_bindgen(js_name = canonicalSphericalHp)]
pub fn canonical_spherical_hp(r: f64, h: f64, p: f64) -> Vec<f64> {
    let s = spherical::hp_canonical(hp(Call("canonicalSphericalHp"), r, h, p));
    out([s.r, s.h, s.p])
}

/// The alias (h + π, π − p) of the same point.
#[wasm_bindgen(js_name = sphericalHpAlias)]
pub fn spherical_hp_alias(r: f64, h: f64, p: f64) -> Vec<f64> {
    let s = spherical::hp_alias(hp(Call("sphericalHpAlias"), r, h, p));
    out([s.r, s.h, s.p])
}
