//! Tier 3: invariants over 10,000 cases each, with generators that over-sample the hard
//! cases: the poles (p = ±π/2 and ±(π/2 ∓ 10⁻ᵏ)), ±π, q·q' ≈ 0 and ±1, ties, t outside [0, 1].

mod common;
use common::*;

use glam::{DMat3, DQuat, DVec2, DVec3};
use maths3d::angles::{atan2, wrap_pi};
use maths3d::conversions::*;
use maths3d::euler::{self, is_canonical, Euler};
use maths3d::interpolation::{nlerp, slerp, Arc};
use maths3d::matrix::{orthonormality_error, orthonormalize};
use maths3d::polar::{self, Polar};
use maths3d::quaternion as quat;
use maths3d::spherical::{self, SphericalHp};
use proptest::prelude::*;
use proptest::sample::select;
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

const SPECIAL_ANGLES: [f64; 11] = [
    0.0,
    PI,
    -PI,
    FRAC_PI_2,
    -FRAC_PI_2,
    TAU,
    -TAU,
    FRAC_PI_4,
    3.0 * PI,
    -3.0 * PI,
    -0.0,
];

fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -4.0 * PI..4.0 * PI,
        1 => select(SPECIAL_ANGLES.to_vec()),
        2 => (select(SPECIAL_ANGLES.to_vec()), 1i32..=15, any::<bool>())
            .prop_map(|(a, k, up)| if up { a + 10f64.powi(-k) } else { a - 10f64.powi(-k) }),
    ]
}

/// Pitch near and at the poles, most of the time.
fn pitch() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -PI..PI,
        1 => select(vec![FRAC_PI_2, -FRAC_PI_2]),
        3 => (1i32..=15, any::<bool>(), any::<bool>()).prop_map(|(k, north, inside)| {
            let d = 10f64.powi(-k);
            let p = if inside { FRAC_PI_2 - d } else { FRAC_PI_2 + d };
            if north { p } else { -p }
        }),
    ]
}

fn euler_angles() -> impl Strategy<Value = Euler> {
    (angle(), pitch(), angle()).prop_map(|(h, p, b)| Euler::new(h, p, b))
}

fn random_unit_quat() -> impl Strategy<Value = DQuat> {
    (-1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0, -1.0f64..1.0)
        .prop_filter("not too short", |(w, x, y, z)| {
            w * w + x * x + y * y + z * z > 1e-4
        })
        .prop_map(|(w, x, y, z)| quat::from_wxyz([w, x, y, z]).normalize())
}

fn special_quat() -> impl Strategy<Value = DQuat> {
    let s = 0.5;
    let r = std::f64::consts::FRAC_1_SQRT_2;
    select(vec![
        [1.0, 0.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [s, s, s, s],
        [s, -s, s, -s],
        [-s, s, s, s],
        [0.0, r, r, 0.0],
        [r, r, 0.0, 0.0],
        [r, 0.0, 0.0, -r],
    ])
    .prop_map(quat::from_wxyz)
}

fn unit_quat() -> impl Strategy<Value = DQuat> {
    prop_oneof![
        3 => random_unit_quat(),
        3 => euler_angles().prop_map(euler_to_quaternion),
        1 => special_quat(),
    ]
}

/// A second quaternion close to q, opposite to it, orthogonal to it, or anywhere.
fn quat_pair() -> impl Strategy<Value = (DQuat, DQuat)> {
    (unit_quat(), unit_quat(), 1i32..=15, 0usize..5).prop_map(|(q0, other, k, kind)| {
        let small = DQuat::from_axis_angle(DVec3::new(0.3, -0.5, 0.8).normalize(), 10f64.powi(-k));
        let half_turn = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, -2.0) / 3.0, PI);
        let q1 = match kind {
            0 => other,
            1 => q0 * small,
            2 => -(q0 * small),
            3 => q0 * half_turn, // q0 · q1 = 0
            _ => -q0,
        };
        (q0, q1)
    })
}

fn t_param() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -1.0f64..2.0,
        1 => select(vec![0.0, 1.0, 0.5, -0.0, 1e-12, 1.0 - 1e-12, -0.5, 1.5]),
    ]
}

fn rebuild_error(r: DMat3, e: Euler) -> f64 {
    max_entry_diff(r, euler_to_matrix(e))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    #[test]
    fn wrap_pi_lands_in_range_is_idempotent_and_keeps_the_angle(a in angle()) {
        let w = wrap_pi(a);
        prop_assert!(w > -PI && w <= PI, "wrapPi({a}) = {w}");
        prop_assert_eq!(wrap_pi(w), w);
        let turns = (w - a) / TAU;
        prop_assert!((turns - turns.round()).abs() < 1e-9, "turns {turns}");
    }

    #[test]
    fn atan2_lands_in_range_and_points_at_the_input(x in -10.0f64..10.0, y in -10.0f64..10.0) {
        let a = atan2(y, x);
        prop_assert!(a > -PI && a <= PI);
        let r = x.hypot(y);
        prop_assert!((r * a.cos() - x).abs() < 1e-12 && (r * a.sin() - y).abs() < 1e-12);
    }

    #[test]
    fn euler_to_quaternion_is_unit_and_euler_to_matrix_is_a_rotation(e in euler_angles()) {
        let q = euler_to_quaternion(e);
        prop_assert!((q.length() - 1.0).abs() < 1e-15, "‖q‖ − 1 = {:e}", q.length() - 1.0);
        let r = euler_to_matrix(e);
        prop_assert!(orthonormality_error(r) < 1e-15, "orthonormality {:e}", orthonormality_error(r));
        prop_assert!((r.determinant() - 1.0).abs() < 1e-15, "det {}", r.determinant());
    }

    #[test]
    fn canonical_euler_is_in_range_idempotent_and_the_same_orientation(e in euler_angles()) {
        let c = euler::canonical(e);
        prop_assert!(is_canonical(c), "canonical({:?}) = {:?}", e.to_degrees(), c.to_degrees());
        prop_assert_eq!(euler::canonical(c), c);
        let err = max_entry_diff(euler_to_matrix(e), euler_to_matrix(c));
        prop_assert!(err < 1e-12, "orientation moved by {err:e}");
    }

    #[test]
    fn matrix_to_euler_is_canonical_and_rebuilds_the_matrix_to_1e_9(e in euler_angles()) {
        let r = euler_to_matrix(e);
        let x = matrix_to_euler(r);
        prop_assert!(is_canonical(x), "{:?} → {:?}", e.to_degrees(), x.to_degrees());
        let err = rebuild_error(r, x);
        prop_assert!(err <= 1e-9, "{:?}: rebuilt with error {err:e}", e.to_degrees());
    }

    #[test]
    fn quaternion_to_euler_is_canonical_rebuilds_to_1e_9_and_ignores_the_sign(q in unit_quat()) {
        let r = quaternion_to_matrix(q);
        for qq in [q, -q] {
            let x = quaternion_to_euler(qq);
            prop_assert!(is_canonical(x), "{:?} → {:?}", quat::to_wxyz(qq), x.to_degrees());
            let err = rebuild_error(r, x);
            prop_assert!(err <= 1e-9, "{:?}: rebuilt with error {err:e}", quat::to_wxyz(qq));
        }
    }

    #[test]
    fn matrix_to_quaternion_inverts_quaternion_to_matrix_up_to_sign(q in unit_quat()) {
        let back = matrix_to_quaternion(quaternion_to_matrix(q));
        prop_assert!((back.length() - 1.0).abs() < 1e-15);
        let d = quat_diff_up_to_sign(q, back);
        prop_assert!(d < 1e-14, "{:?} → {:?} ({d:e})", quat::to_wxyz(q), quat::to_wxyz(back));
    }

    #[test]
    fn q_and_minus_q_are_the_same_rotation(q in unit_quat(), v in prop::array::uniform3(-5.0f64..5.0)) {
        let v = DVec3::from_array(v);
        let a = quat::rotate_vector(q, v);
        let b = quat::rotate_vector(-q, v);
        prop_assert!(a.distance(b) < 1e-13);
        prop_assert!(max_entry_diff(quaternion_to_matrix(q), quaternion_to_matrix(-q)) < 1e-15);
        prop_assert!((a.length() - v.length()).abs() < 1e-13, "rotation changed a length");
    }

    #[test]
    fn hamilton_product_is_associative_norm_multiplicative_and_inverts_in_reverse_order(
        a in unit_quat(), b in unit_quat(), c in unit_quat(), k in 0.1f64..3.0
    ) {
        let a = a * k;
        let left = (a * b) * c;
        let right = a * (b * c);
        prop_assert!((left - right).length() < 1e-13);
        prop_assert!(((a * b).length() - a.length() * b.length()).abs() < 1e-13);
        let inv = quat::inverse(a * b);
        let rev = quat::inverse(b) * quat::inverse(a);
        prop_assert!((inv - rev).length() < 1e-13);
    }

    #[test]
    fn slerp_is_unit_hits_its_ends_and_equals_the_algebraic_form((q0, q1) in quat_pair(), t in t_param()) {
        let s = slerp(q0, q1, t);
        prop_assert!(s.is_finite(), "slerp gave {:?}", quat::to_wxyz(s));
        prop_assert!((s.length() - 1.0).abs() < 1e-15);
        prop_assert!(quat_diff_up_to_sign(slerp(q0, q1, 0.0), q0) < 1e-15);
        prop_assert!(quat_diff_up_to_sign(slerp(q0, q1, 1.0), q1) < 1e-14);
        // the arc's far end is q1 or −q1, whichever is nearer q0 (at q0 · q1 = 0 both are)
        let arc = Arc::new(q0, q1, false);
        prop_assert!(arc.q0.dot(arc.q1) >= -1e-15, "took the long way: {}", arc.q0.dot(arc.q1));
        let algebraic = quat::pow(quat::difference(arc.q0, arc.q1), t) * arc.q0;
        let d = quat_diff_up_to_sign(algebraic, s);
        prop_assert!(d < 1e-12, "t = {t}: (q1 q0⁻¹)ᵗ q0 and slerp differ by {d:e}");
    }

    #[test]
    fn slerp_turns_at_constant_speed((q0, q1) in quat_pair(), t1 in t_param(), t2 in t_param()) {
        let angle = |a: DQuat, b: DQuat| {
            let d = b * a.conjugate();
            2.0 * d.xyz().length().atan2(d.w.abs())
        };
        let total = angle(q0, q1);
        let part = angle(slerp(q0, q1, t1), slerp(q0, q1, t2));
        let expected = ((t1 - t2).abs() * total) % TAU;
        let expected = if expected > PI { TAU - expected } else { expected };
        prop_assert!((part - expected).abs() < 1e-9, "expected {expected}, got {part}");
    }

    #[test]
    fn nlerp_is_unit_hits_its_ends_and_takes_the_short_way((q0, q1) in quat_pair(), t in t_param()) {
        let n = nlerp(q0, q1, t);
        prop_assert!(n.is_finite());
        prop_assert!((n.length() - 1.0).abs() < 1e-15);
        prop_assert!(quat_diff_up_to_sign(nlerp(q0, q1, 0.0), q0) < 1e-15);
        prop_assert!(quat_diff_up_to_sign(nlerp(q0, q1, 1.0), q1) < 1e-15);
        let mid = nlerp(q0, q1, 0.5);
        prop_assert!(quat_diff_up_to_sign(mid, slerp(q0, q1, 0.5)) < 1e-12, "the middles differ");
    }

    #[test]
    fn log_exp_and_pow_agree(q in unit_quat(), a in -3.0f64..3.0, b in -3.0f64..3.0) {
        let back = quat::exp(quat::log(q));
        prop_assert!((back - q).length() < 1e-14, "exp(log q) = {:?}", quat::to_wxyz(back));
        let lhs = quat::pow(q, a) * quat::pow(q, b);
        let rhs = quat::pow(q, a + b);
        prop_assert!((lhs - rhs).length() < 1e-12);
        prop_assert!((quat::pow(q, 1.0) - q).length() < 1e-14);
        prop_assert!((quat::pow(q, 0.0) - DQuat::IDENTITY).length() < 1e-15);
        prop_assert!((quat::pow(q, 2.0) - quat::pow(-q, 2.0)).length() < 1e-13);
    }

    #[test]
    fn axis_angle_round_trips(q in unit_quat()) {
        let (n, theta) = quat::to_axis_angle(q);
        let back = quat::from_axis_angle(n, theta).unwrap();
        prop_assert!((back - q).length() < 1e-14);
        prop_assert!((0.0..=TAU).contains(&theta));
    }

    #[test]
    fn orthonormalize_repairs_a_drifted_matrix(e in euler_angles(), noise in prop::array::uniform9(-1e-3f64..1e-3)) {
        let r = euler_to_matrix(e) + DMat3::from_cols_array(&noise);
        let fixed = orthonormalize(r);
        prop_assert!(orthonormality_error(fixed) < 1e-14);
        prop_assert!((fixed.determinant() - 1.0).abs() < 1e-14);
        prop_assert!(max_entry_diff(fixed, euler_to_matrix(e)) < 1e-2);
    }

    #[test]
    fn canonical_polar_is_in_range_idempotent_and_the_same_point(r in -10.0f64..10.0, theta in angle()) {
        let p = Polar::new(r, theta);
        let c = polar::canonical(p);
        prop_assert!(c.r >= 0.0 && c.theta > -PI && c.theta <= PI);
        prop_assert!(c.r != 0.0 || c.theta == 0.0);
        prop_assert_eq!(polar::canonical(c), c);
        prop_assert!(polar::to_cartesian(c).distance(polar::to_cartesian(p)) < 1e-12);
    }

    #[test]
    fn polar_round_trip_gives_the_canonical_form(x in -10.0f64..10.0, y in -10.0f64..10.0) {
        let v = DVec2::new(x, y);
        let p = polar::from_cartesian(v);
        prop_assert_eq!(polar::canonical(p), p);
        prop_assert!(polar::to_cartesian(p).distance(v) < 1e-13);
    }

    #[test]
    fn canonical_spherical_hp_is_in_range_idempotent_and_the_same_point(
        r in -5.0f64..5.0, h in angle(), p in prop_oneof![pitch(), angle()]
    ) {
        let s = SphericalHp { r, h, p };
        let c = spherical::hp_canonical(s);
        prop_assert!(c.r >= 0.0 && c.h > -PI && c.h <= PI && c.p.abs() <= FRAC_PI_2, "{c:?}");
        prop_assert!(c.r != 0.0 || (c.h == 0.0 && c.p == 0.0));
        prop_assert!(c.p.abs() != FRAC_PI_2 || c.h == 0.0);
        prop_assert_eq!(spherical::hp_canonical(c), c);
        let d = spherical::hp_to_cartesian(c).distance(spherical::hp_to_cartesian(s));
        prop_assert!(d < 1e-12, "moved by {d:e}");
    }

    #[test]
    fn spherical_round_trips_in_both_conventions(v in prop::array::uniform3(-10.0f64..10.0)) {
        let v = DVec3::from_array(v);
        let s = spherical::from_cartesian(v);
        prop_assert!(s.phi >= 0.0 && s.phi <= PI);
        prop_assert!(spherical::to_cartesian(s).distance(v) < 1e-13);
        let hp = spherical::cartesian_to_hp(v);
        prop_assert_eq!(spherical::hp_canonical(hp), hp);
        prop_assert!(spherical::hp_to_cartesian(hp).distance(v) < 1e-13);
    }

    #[test]
    fn points_next_to_the_vertical_axis_convert_to_canonical_form(
        x in -1e-15f64..1e-15, z in -1e-15f64..1e-15, y in prop_oneof![-5.0f64..-0.5, 0.5f64..5.0]
    ) {
        // so near the axis that the pitch (or φ) rounds to the pole: the canonical form's rule
        // |p| = π/2 ⇒ h = 0 (φ ∈ {0, π} ⇒ θ = 0) must hold, as for a point on the axis
        let v = DVec3::new(x, y, z);
        let hp = spherical::cartesian_to_hp(v);
        prop_assert_eq!(spherical::hp_canonical(hp), hp);
        let s = spherical::from_cartesian(DVec3::new(x, z, y));
        prop_assert!((s.phi != 0.0 && s.phi != PI) || s.theta == 0.0, "{s:?}");
    }

    #[test]
    fn parse_number_never_panics(text in "\\PC{0,12}") {
        let _ = maths3d::input::parse_number(&text);
        let _ = maths3d::input::parse_angle(&text, maths3d::input::AngleUnit::Degrees);
    }

    #[test]
    fn parse_number_reads_french_decimals(x in -1e6f64..1e6) {
        let text = format!("{x:.6}").replace('.', ",").replace('-', "−");
        let v = maths3d::input::parse_number(&text).unwrap();
        prop_assert!((v - x).abs() < 1e-6, "{text} → {v}");
    }
}

/// Not random: a sweep toward both poles that reports the worst rebuild error.
#[test]
fn euler_extraction_stays_accurate_within_1e_minus_15_of_the_poles() {
    let mut worst_m = 0.0f64;
    let mut worst_q = 0.0f64;
    for k in 0..=16 {
        let d = if k == 16 { 0.0 } else { 10f64.powi(-k) };
        for sign in [1.0, -1.0] {
            for (h, b) in [(0.3, 1.1), (-2.9, 3.0), (3.1, -0.2), (1.0, 1.0)] {
                let e = Euler::new(h, sign * (FRAC_PI_2 - d), b);
                let r = euler_to_matrix(e);
                worst_m = worst_m.max(max_entry_diff(r, euler_to_matrix(matrix_to_euler(r))));
                let q = euler_to_quaternion(e);
                worst_q = worst_q.max(max_entry_diff(r, euler_to_matrix(quaternion_to_euler(q))));
            }
        }
    }
    println!("worst rebuild error near the poles: matrix→Euler {worst_m:e}, quaternion→Euler {worst_q:e}");
    assert!(worst_m < 1e-14, "matrix→Euler: {worst_m:e}");
    assert!(worst_q < 1e-14, "quaternion→Euler: {worst_q:e}");
}
