//! Tier 3: every public function over the whole finite f64 range (subnormals, ±0, ±10³⁰⁸,
//! f64::MAX): a finite result, or the core's error, never NaN; ∞ only where the exact result
//! itself is beyond f64::MAX (checked here by computing it scaled). And the degenerate inputs
//! of slerp, slerp the long way, nlerp and the slerp weights.

mod common;
use common::*;

use glam::{DMat3, DQuat, DVec2, DVec3};
use maths3d::angles::{atan2, turns_to_wrap, wrap_pi};
use maths3d::conversions::*;
use maths3d::cylindrical::{self, Cylindrical};
use maths3d::euler::{self, is_canonical, Euler};
use maths3d::interpolation::{nlerp, slerp, slerp_long, slerp_weights, Arc};
use maths3d::polar::{self, Polar};
use maths3d::quaternion as quat;
use maths3d::spherical::{self, Spherical, SphericalHp};
use proptest::prelude::*;
use proptest::sample::select;
use std::f64::consts::{FRAC_PI_2, PI};

const EDGES: [f64; 16] = [
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    1e-310,
    f64::MIN_POSITIVE,
    1.0,
    -1.0,
    PI,
    1e6,
    1e22,
    1e200,
    1e308,
    -1e308,
    f64::MAX,
    -f64::MAX,
];

/// Any finite double: every binade equally often (proptest draws the bits), plus the edges.
fn finite() -> impl Strategy<Value = f64> {
    use proptest::num::f64::{NEGATIVE, NORMAL, POSITIVE, SUBNORMAL, ZERO};
    prop_oneof![
        4 => POSITIVE | NEGATIVE | NORMAL | SUBNORMAL | ZERO,
        2 => select(EDGES.to_vec()),
        1 => -10.0f64..10.0,
    ]
}

fn finite4() -> impl Strategy<Value = DQuat> {
    (finite(), finite(), finite(), finite()).prop_map(|(w, x, y, z)| quat::from_wxyz([w, x, y, z]))
}

fn nonzero_quat() -> impl Strategy<Value = DQuat> {
    finite4().prop_filter("non-zero", |q| quat::check_nonzero(*q).is_ok())
}

fn finite3() -> impl Strategy<Value = DVec3> {
    (finite(), finite(), finite()).prop_map(|(x, y, z)| DVec3::new(x, y, z))
}

/// 2⁻⁶⁰⁰: scales an exact value into range to compare it with f64::MAX.
const DOWN: f64 = 2.409919865102884e-181;

fn beyond_max(scaled_down: f64) -> bool {
    scaled_down > f64::MAX * DOWN
}

fn is_unit(q: DQuat) -> bool {
    q.is_finite() && (q.length() - 1.0).abs() < 1e-14
}

fn in_pi(a: f64) -> bool {
    a > -PI && a <= PI
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    #[test]
    fn angles_are_finite_and_wrap_pi_keeps_the_angle_for_any_double(a in finite(), b in finite()) {
        prop_assert!(in_pi(atan2(a, b)));
        let w = wrap_pi(a);
        prop_assert!(in_pi(w), "wrapPi({a:e}) = {w:e}");
        // the same angle: sine and cosine (the C library's, exact) agree
        let e = (w.sin() - a.sin()).abs().max((w.cos() - a.cos()).abs());
        prop_assert!(e < 1e-9, "wrapPi({a:e}) = {w:e}: sin/cos differ by {e:e}");
        let _ = turns_to_wrap(a);
    }

    #[test]
    fn polar_and_cylindrical_forms_are_finite_for_any_double(r in finite(), t in finite(), z in finite()) {
        let v = polar::to_cartesian(Polar::new(r, t));
        prop_assert!(v.is_finite(), "polarToCartesian({r:e}, {t:e}) = {v:?}");
        let c = polar::canonical(Polar::new(r, t));
        prop_assert!(c.r.is_finite() && c.r >= 0.0 && in_pi(c.theta), "canonicalPolar({r:e}, {t:e}) = {c:?}");
        let p = polar::from_cartesian(DVec2::new(r, t));
        let exact = (r * DOWN).hypot(t * DOWN);
        prop_assert!(in_pi(p.theta) && (p.r.is_finite() || beyond_max(exact)), "cartesianToPolar({r:e}, {t:e}) = {p:?}");
        let cy = cylindrical::from_cartesian(DVec3::new(r, t, z));
        prop_assert!(in_pi(cy.theta) && (cy.r.is_finite() || beyond_max(exact)), "{cy:?}");
        let back = cylindrical::to_cartesian(Cylindrical { r, theta: t, z });
        prop_assert!(back.is_finite());
    }

    #[test]
    fn spherical_forms_are_finite_for_any_double(v in finite3()) {
        let exact = (v * DOWN).length();
        let s = spherical::from_cartesian(v);
        prop_assert!(s.theta.is_finite() && s.phi.is_finite() && (s.r.is_finite() || beyond_max(exact)), "cartesianToSpherical({v:?}) = {s:?}");
        let hp = spherical::cartesian_to_hp(v);
        prop_assert!(hp.h.is_finite() && hp.p.is_finite() && (hp.r.is_finite() || beyond_max(exact)), "cartesianToSphericalHp({v:?}) = {hp:?}");
        let (r, a, b) = (v.x, v.y, v.z);
        let math = spherical::to_cartesian(Spherical { r, theta: a, phi: b });
        prop_assert!(math.is_finite(), "sphericalToCartesian = {math:?}");
        let game = spherical::hp_to_cartesian(SphericalHp { r, h: a, p: b });
        prop_assert!(game.is_finite(), "sphericalHpToCartesian = {game:?}");
        let c = spherical::canonical(Spherical { r, theta: a, phi: b });
        prop_assert!(c.r >= 0.0 && in_pi(c.theta) && (0.0..=PI).contains(&c.phi), "canonicalSpherical({v:?}) = {c:?}");
        let c = spherical::hp_canonical(SphericalHp { r, h: a, p: b });
        prop_assert!(c.r >= 0.0 && in_pi(c.h) && c.p.abs() <= FRAC_PI_2, "canonicalSphericalHp({v:?}) = {c:?}");
    }

    #[test]
    fn euler_forms_are_finite_and_canonical_for_any_double(v in finite3()) {
        let e = Euler::new(v.x, v.y, v.z);
        let c = euler::canonical(e);
        prop_assert!(is_canonical(c), "canonicalEuler({v:?}) = {c:?}");
        let m = euler_to_matrix(e);
        prop_assert!(m.is_finite() && maths3d::matrix::check_rotation(m).is_ok(), "eulerToMatrix({v:?}) = {m:?}");
        let q = euler_to_quaternion(e);
        prop_assert!(is_unit(q), "eulerToQuaternion({v:?}) = {q:?}");
        // the canonical form is the same orientation
        let diff = max_entry_diff(m, euler_to_matrix(c));
        prop_assert!(diff < 1e-9, "canonical({v:?}) = {c:?}: matrices differ by {diff:e}");
        let back = matrix_to_euler(m);
        prop_assert!(is_canonical(back) && max_entry_diff(m, euler_to_matrix(back)) < 1e-9);
        let back = quaternion_to_euler(q);
        prop_assert!(is_canonical(back) && max_entry_diff(m, euler_to_matrix(back)) < 1e-9);
        prop_assert!(is_unit(matrix_to_quaternion(m)));
    }

    #[test]
    fn quaternion_functions_are_finite_for_any_nonzero_quaternion(q in nonzero_quat(), v in finite3(), t in finite()) {
        let n = quat::normalize(q);
        prop_assert!(is_unit(n), "quatNormalize({:?}) = {:?}", quat::to_wxyz(q), quat::to_wxyz(n));
        let norm = quat::norm(q);
        prop_assert!(norm > 0.0 && (norm.is_finite() || beyond_max(quat::norm(q * DOWN))), "quatNorm = {norm:e}");
        let inv = quat::inverse(q);
        prop_assert!(inv.is_finite() || quat::norm(q) < 1.0 / f64::MAX, "quatInverse({:?}) = {:?}", quat::to_wxyz(q), quat::to_wxyz(inv));
        prop_assert!(quaternion_to_matrix(q).is_finite());
        let e = quaternion_to_euler(q);
        prop_assert!(is_canonical(e), "quaternionToEuler({:?}) = {e:?}", quat::to_wxyz(q));
        let dn = max_entry_diff(quaternion_to_matrix(q), euler_to_matrix(e));
        prop_assert!(dn < 1e-9, "quaternionToEuler rebuilds to {dn:e}");
        let (axis, angle) = quat::to_axis_angle(q);
        prop_assert!(axis.is_finite() && (axis.length() - 1.0).abs() < 1e-14 && angle.is_finite());
        let l = quat::log(q);
        prop_assert!(l.is_finite(), "quatLog({:?}) = {:?}", quat::to_wxyz(q), quat::to_wxyz(l));
        // a normalized q has ‖q‖ = 1 ± 2⁻⁵², so ‖q‖ᵗ stays finite for |t| ≤ 10¹⁵
        let p = quat::pow(n, t.clamp(-1e15, 1e15));
        prop_assert!(p.is_finite(), "quatPow(unit, {t:e}) = {:?}", quat::to_wxyz(p));
        let p = quat::pow(q, t);
        prop_assert!(!p.is_nan(), "quatPow({:?}, {t:e}) = {:?}", quat::to_wxyz(q), quat::to_wxyz(p));
        match quat::from_axis_angle(v, t) {
            Ok(a) => prop_assert!(is_unit(a), "quatFromAxisAngle({v:?}, {t:e}) = {a:?}"),
            Err(_) => prop_assert_eq!(v, DVec3::ZERO),
        }
        let r = quat::rotate_vector(q, v);
        let exact = (v * DOWN).length();
        prop_assert!(r.is_finite() || exact > f64::MAX * DOWN / 2.0, "quatRotateVector({v:?}) = {r:?}");
        let d = quat::difference(n, quat::normalize(n * n));
        prop_assert!(d.is_finite());
    }

    #[test]
    fn interpolations_are_unit_for_any_nonzero_quaternions_and_any_t(q0 in nonzero_quat(), q1 in nonzero_quat(), t in finite()) {
        for (name, q) in [("slerp", slerp(q0, q1, t)), ("slerpLong", slerp_long(q0, q1, t)), ("nlerp", nlerp(q0, q1, t))] {
            prop_assert!(is_unit(q), "{name}({:?}, {:?}, {t:e}) = {:?}", quat::to_wxyz(q0), quat::to_wxyz(q1), quat::to_wxyz(q));
        }
        for (name, q) in [("slerp", slerp(q0, q0, t)), ("nlerp", nlerp(q0, -q0, t))] {
            let d = quat_diff_up_to_sign(quat::normalize(q0), q);
            prop_assert!(d < 1e-15, "{name}(q, ±q, {t:e}) moved by {d:e}");
        }
    }

    #[test]
    fn slerp_weights_are_finite_for_every_angle_below_pi_and_any_t(omega in 0.0f64..PI, t in finite()) {
        let (k0, k1) = slerp_weights(omega, t);
        prop_assert!(k0.is_finite() && k1.is_finite(), "slerpWeights({omega:e}, {t:e}) = ({k0:e}, {k1:e})");
    }

    #[test]
    fn slerp_weights_put_the_point_at_t_omega_on_the_unit_circle(omega in 1e-9f64..3.1, t in -3.0f64..4.0) {
        // v0 = (1, 0), v1 = (cos ω, sin ω): k0 v0 + k1 v1 = (cos tω, sin tω)
        let (k0, k1) = slerp_weights(omega, t);
        let (x, y) = (k0 + k1 * omega.cos(), k1 * omega.sin());
        let (ex, ey) = ((t * omega).cos(), (t * omega).sin());
        let tol = 1e-12 * (1.0 + k0.abs() + k1.abs());
        prop_assert!((x - ex).abs() < tol && (y - ey).abs() < tol,
            "ω = {omega:e}, t = {t}: expected ({ex}, {ey}), got ({x}, {y})");
    }

    #[test]
    fn slerp_long_between_equal_orientations_turns_fully_about_upright_y(q in nonzero_quat(), t in -3.0f64..4.0, flip in any::<bool>()) {
        let u = quat::normalize(q);
        let q1 = if flip { -q } else { q };
        let expected = DQuat::from_xyzw(0.0, (PI * t).sin(), 0.0, (PI * t).cos()) * u;
        let got = slerp_long(q, q1, t);
        let d = (got - expected).length();
        prop_assert!(d < 1e-14, "slerpLong(q, {}q, {t}): expected {:?}, got {:?}, difference {d:e}",
            if flip { "−" } else { "" }, quat::to_wxyz(expected), quat::to_wxyz(got));
    }
}

#[test]
fn slerp_long_of_equal_orientations_is_defined_at_the_reported_t() {
    let q = euler_to_quaternion(Euler::from_degrees(30.0, 45.0, 60.0));
    for t in [0.5, 1.5, 0.0, 1.0, 0.25, -0.5, 1e308, -1e308, f64::MAX] {
        let got = slerp_long(q, q, t);
        assert!(
            is_unit(got),
            "slerpLong(q, q, {t:e}) = {:?}",
            quat::to_wxyz(got)
        );
    }
    // t = ½: heading + 180°, the middle of the full turn
    let half = slerp_long(q, q, 0.5);
    let expected = DQuat::from_rotation_y(PI) * q;
    assert_slice_close(
        "slerpLong(q, q, ½)",
        &quat::to_wxyz(expected),
        &quat::to_wxyz(half),
        1e-15,
    );
    // t = 1: the full turn, −q
    assert_slice_close(
        "slerpLong(q, q, 1)",
        &quat::to_wxyz(-q),
        &quat::to_wxyz(slerp_long(q, q, 1.0)),
        1e-15,
    );
    // a scaled copy of q (normalized to q up to rounding) is the same case
    let arc = Arc::new(q, q * 3.0, true);
    assert!((arc.omega - PI).abs() < 1e-15, "ω = {}", arc.omega);
    assert_slice_close(
        "slerpLong(q, 3q, ½)",
        &quat::to_wxyz(expected),
        &quat::to_wxyz(arc.at(0.5)),
        1e-14,
    );
}

#[test]
fn slerp_and_nlerp_extrapolate_to_huge_t_without_nan() {
    let q0 = euler_to_quaternion(Euler::from_degrees(10.0, 20.0, 30.0));
    let q1 = euler_to_quaternion(Euler::from_degrees(-120.0, 40.0, 5.0));
    for t in [1e308, -1e308, f64::MAX, -f64::MAX, 1e30, 5e-324] {
        for (name, q) in [
            ("slerp", slerp(q0, q1, t)),
            ("slerpLong", slerp_long(q0, q1, t)),
            ("nlerp", nlerp(q0, q1, t)),
            ("nlerp(q, q)", nlerp(q0, q0, t)),
        ] {
            assert!(is_unit(q), "{name}(…, {t:e}) = {:?}", quat::to_wxyz(q));
        }
    }
    // slerp at t = 10⁸ is the rotation by 10⁸ times the arc: check against the closed form
    let arc = Arc::new(q0, q1, false);
    let t = 1e8;
    let d = quat::difference(q0, arc.q1);
    let (axis, angle) = quat::to_axis_angle(d);
    let expected = quat::from_axis_angle(axis, angle * t).unwrap() * q0;
    assert_quat_close_up_to_sign("slerp(q0, q1, 1e8)", expected, slerp(q0, q1, t), 1e-6);
}

#[test]
fn slerp_weights_at_zero_and_subnormal_angles_are_the_lerp_weights() {
    for omega in [0.0, 5e-324, 1e-310, 1e-200, 1e-9] {
        for t in [0.0, 0.3, 1.0, -2.0, 7.5] {
            let (k0, k1) = slerp_weights(omega, t);
            assert_close(&format!("k0({omega:e}, {t})"), 1.0 - t, k0, 1e-12);
            assert_close(&format!("k1({omega:e}, {t})"), t, k1, 1e-12);
        }
    }
    let (k0, k1) = slerp_weights(PI.next_down(), 0.5);
    assert!(k0.is_finite() && k1.is_finite(), "near π: ({k0:e}, {k1:e})");
    let (k0, k1) = slerp_weights(1.0, 1e308);
    assert!(
        k0.is_finite() && k1.is_finite(),
        "t = 1e308: ({k0:e}, {k1:e})"
    );
}

#[test]
fn subnormal_quaternions_normalize_to_their_direction() {
    let u = quat::from_wxyz([0.5, -0.5, 0.5, 0.5]);
    for scale in [1e-300, 1e-310, 1e-320, 1e300, 1e308] {
        let q = u * scale;
        let n = quat::normalize(q);
        assert_slice_close(
            &format!("quatNormalize(u · {scale:e})"),
            &quat::to_wxyz(u),
            &quat::to_wxyz(n),
            1e-3_f64.min(1e-15 / (scale / 1e-308).min(1.0)),
        );
        let l = nlerp(q, q, 0.5);
        assert_slice_close(
            &format!("nlerp(u · {scale:e}, same, ½)"),
            &quat::to_wxyz(u),
            &quat::to_wxyz(l),
            1e-3,
        );
        let s = slerp(q, quat::from_wxyz([1.0, 0.0, 0.0, 0.0]) * scale, 0.0);
        assert_slice_close(
            &format!("slerp(u · {scale:e}, …, 0)"),
            &quat::to_wxyz(u),
            &quat::to_wxyz(s),
            1e-3,
        );
    }
}

#[test]
fn huge_angles_have_finite_matrices_and_canonical_forms() {
    let m = euler_to_matrix(Euler::new(1e308, 0.0, 0.0));
    let (s, c) = (1e308f64.sin(), 1e308f64.cos());
    let expected = DMat3::from_cols(DVec3::new(c, 0.0, -s), DVec3::Y, DVec3::new(s, 0.0, c));
    assert_mat_close("eulerToMatrix(1e308, 0, 0)", expected, m, 1e-15);
    let w = wrap_pi(1e308);
    assert_close("wrapPi(1e308): sin", 1e308f64.sin(), w.sin(), 1e-15);
    assert_close("wrapPi(1e308): cos", 1e308f64.cos(), w.cos(), 1e-15);
    // at the pole, heading − bank of two huge angles would overflow
    let e = euler::canonical(Euler::new(1e308, FRAC_PI_2, -1e308));
    assert!(
        is_canonical(e),
        "canonicalEuler(1e308, 90°, −1e308) = {e:?}"
    );
}

#[test]
fn cartesian_to_spherical_of_huge_coordinates_has_a_finite_radius() {
    let v = DVec3::new(1e308, 1e308, -1e308);
    let r = 3f64.sqrt() * 1e308;
    let s = spherical::cartesian_to_hp(v);
    assert_close(
        "cartesianToSphericalHp(1e308, 1e308, −1e308).r",
        r,
        s.r,
        1e293,
    );
    let s = spherical::from_cartesian(v);
    assert_close(
        "cartesianToSpherical(1e308, 1e308, −1e308).r",
        r,
        s.r,
        1e293,
    );
    let tiny = spherical::from_cartesian(DVec3::new(3e-320, 0.0, 4e-320));
    assert_close("cartesianToSpherical of subnormals", 5e-320, tiny.r, 1e-322);
}

#[test]
fn rotations_of_huge_and_subnormal_vectors_keep_their_length() {
    let q = euler_to_quaternion(Euler::from_degrees(30.0, 45.0, 60.0));
    for v in [
        DVec3::new(1e308, -1e308, 0.5e308),
        DVec3::new(3e-320, 0.0, -4e-320),
    ] {
        let r = quat::rotate_vector(q, v);
        let scale = v.abs().max_element();
        let (a, b) = ((r / scale).length(), (v / scale).length());
        assert!(
            r.is_finite() && (a - b).abs() < 1e-3,
            "quatRotateVector({v:?}) = {r:?}"
        );
    }
    let q = quat::from_axis_angle(DVec3::new(0.0, 1e-320, 0.0), 1.0)
        .expect("a subnormal axis is a direction");
    assert_quat_close_up_to_sign(
        "quatFromAxisAngle(subnormal y, 1)",
        DQuat::from_rotation_y(1.0),
        q,
        1e-15,
    );
}

#[test]
fn determinants_of_huge_and_tiny_entries_are_exact_when_they_fit() {
    use maths3d::matrix::determinant;
    let r = euler_to_matrix(Euler::from_degrees(30.0, 45.0, 60.0));
    for k in [-340, -200, -100, 0, 100, 200, 340] {
        let s = 2f64.powi(k);
        let expected = 2f64.powi(3 * k);
        let got = determinant(r * s);
        assert!(
            (got / expected - 1.0).abs() < 1e-14,
            "det(2^{k} R): expected {expected:e}, got {got:e}"
        );
    }
    let m = DMat3::from_diagonal(DVec3::new(1e200, 1e200, 1e-250));
    assert_close(
        "det diag(1e200, 1e200, 1e-250)",
        1e150,
        determinant(m),
        1e136,
    );
    let m = DMat3::from_diagonal(DVec3::new(1e200, 1e-200, -3.0));
    assert_close("det diag(1e200, 1e-200, −3)", -3.0, determinant(m), 1e-15);
    assert_eq!(
        determinant(DMat3::IDENTITY * 1e200),
        f64::INFINITY,
        "det(1e200 I) = 1e600"
    );
    assert_eq!(
        determinant(DMat3::from_cols(DVec3::X, DVec3::ZERO, DVec3::Z)),
        0.0
    );
    // singular, of huge entries (their products overflow): exactly 0
    let rank2 = DMat3::from_cols(
        DVec3::splat(1e200),
        DVec3::new(1e200, -1e200, 1e200),
        DVec3::splat(1e200),
    );
    assert_eq!(determinant(rank2), 0.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    #[test]
    fn determinants_are_finite_or_beyond_max(a in finite3(), b in finite3(), c in finite3()) {
        let m = DMat3::from_cols(a, b, c);
        let d = maths3d::matrix::determinant(m);
        prop_assert!(!d.is_nan(), "det({m:?}) = NaN");
        let check = maths3d::matrix::check_rotation(m);
        if let Err(maths3d::error::MathError::NotOrthonormal { error }) = check {
            prop_assert!(error.is_finite(), "orthonormality error {error}");
        }
        if let Err(maths3d::error::MathError::Reflection { determinant }) = check {
            prop_assert!(determinant.is_finite(), "reported determinant {determinant}");
        }
    }
}
