//! Tier 1: the reference values of CONVENTIONS.md §4 and of the lessons.
// The table is copied as CONVENTIONS.md prints it (7 digits), not as named constants.
#![allow(clippy::approx_constant)]

mod common;
use common::*;

use glam::{DMat3, DQuat, DVec3};
use maths3d::angles::{atan2, radians, wrap_pi};
use maths3d::conversions::*;
use maths3d::euler::{canonical, Euler};
use maths3d::interpolation::slerp;
use maths3d::matrix::{from_row_major, to_row_major};
use maths3d::polar::{self, Polar};
use maths3d::quaternion::{from_wxyz, log, to_wxyz};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// (h, p, b) in degrees, q = [w, x, y, z], M row-major.
const TABLE: [([f64; 3], [f64; 4], [f64; 9]); 5] = [
    (
        [90.0, 0.0, 0.0],
        [0.7071068, 0.0, 0.7071068, 0.0],
        [0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0],
    ),
    (
        [0.0, 90.0, 0.0],
        [0.7071068, 0.7071068, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0],
    ),
    (
        [0.0, 0.0, 90.0],
        [0.7071068, 0.0, 0.0, 0.7071068],
        [0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
    ),
    (
        [30.0, 45.0, 60.0],
        [0.8223632, 0.4396797, 0.0222600, 0.3604234],
        [
            0.7391989, 0.6123724, 0.2803301, -0.5732233, 0.3535534, 0.7391989, 0.3535534,
            -0.7071068, 0.6123724,
        ],
    ),
    (
        [180.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0],
    ),
];

/// The table has 7 significant digits.
const TABLE_TOL: f64 = 5e-8;

#[test]
fn euler_to_quaternion_matches_the_reference_table() {
    for (e, q, _) in TABLE {
        let got = to_wxyz(euler_to_quaternion(Euler::from_degrees(e[0], e[1], e[2])));
        assert_slice_close(&format!("q{e:?}"), &q, &got, TABLE_TOL);
    }
}

#[test]
fn euler_to_matrix_matches_the_reference_table() {
    for (e, _, m) in TABLE {
        let got = to_row_major(euler_to_matrix(Euler::from_degrees(e[0], e[1], e[2])));
        assert_slice_close(&format!("M{e:?}"), &m, &got, TABLE_TOL);
    }
}

#[test]
fn quaternion_to_matrix_matches_the_reference_table() {
    for (e, q, m) in TABLE {
        let got = to_row_major(quaternion_to_matrix(from_wxyz(q)));
        assert_slice_close(&format!("M(q{e:?})"), &m, &got, 2e-7);
    }
}

#[test]
fn matrix_to_quaternion_matches_the_reference_table_up_to_sign() {
    for (e, q, m) in TABLE {
        let got = matrix_to_quaternion(from_row_major(m));
        assert_quat_close_up_to_sign(&format!("q(M{e:?})"), from_wxyz(q), got, 2e-7);
    }
}

#[test]
fn matrix_and_quaternion_to_euler_give_back_the_reference_angles() {
    for (e, q, m) in TABLE {
        let from_m = matrix_to_euler(euler_to_matrix(Euler::from_degrees(e[0], e[1], e[2])));
        let from_q = quaternion_to_euler(from_wxyz(q));
        assert_slice_close(&format!("euler(M{e:?})"), &e, &from_m.to_degrees(), 1e-12);
        // the table's q has 7 digits: 1e-5 degrees
        assert_slice_close(&format!("euler(q{e:?})"), &e, &from_q.to_degrees(), 1e-5);
        let _ = m;
    }
}

#[test]
fn reference_matrix_pitch_90_sends_forward_down() {
    let r = euler_to_matrix(Euler::from_degrees(0.0, 90.0, 0.0));
    let forward = r * DVec3::Z;
    assert_slice_close(
        "forward after pitch 90°",
        &[0.0, -1.0, 0.0],
        &forward.to_array(),
        1e-15,
    );
}

#[test]
fn canonical_euler_reference_cases() {
    let cases = [
        ([30.0, 90.0, 20.0], [10.0, 90.0, 0.0]),
        ([30.0, -90.0, 20.0], [50.0, -90.0, 0.0]),
        ([30.0, 100.0, 20.0], [-150.0, 80.0, -160.0]),
        ([0.0, 450.0, 0.0], [0.0, 90.0, 0.0]),
        ([200.0, 0.0, -190.0], [-160.0, 0.0, 170.0]),
        ([0.0, 135.0, 0.0], [180.0, 45.0, 180.0]),
    ];
    for (input, expected) in cases {
        let c = canonical(Euler::from_degrees(input[0], input[1], input[2]));
        assert_slice_close(
            &format!("canonical{input:?}"),
            &expected,
            &c.to_degrees(),
            1e-12,
        );
    }
}

#[test]
fn heading_180_pitch_45_bank_180_is_pitch_135() {
    // The lesson's alias: (180°, 45°, 180°) and (0°, 135°, 0°) are one orientation.
    let a = euler_to_matrix(Euler::from_degrees(180.0, 45.0, 180.0));
    let b = euler_to_matrix(Euler::from_degrees(0.0, 135.0, 0.0));
    assert_mat_close("(180, 45, 180) vs (0, 135, 0)", b, a, 1e-15);
}

#[test]
fn gimbal_lock_heading_45_then_pitch_90_is_pitch_90_then_bank_minus_45() {
    let a = euler_to_matrix(Euler::from_degrees(45.0, 90.0, 0.0));
    let b = euler_to_matrix(Euler::from_degrees(0.0, 90.0, -45.0));
    assert_mat_close("(45, 90, 0) vs (0, 90, −45)", a, b, 1e-15);
}

#[test]
fn canonical_polar_reference_case() {
    let c = polar::canonical(Polar::new(-5.0, radians(-720.0)));
    assert_close("r", 5.0, c.r, 0.0);
    assert_close("θ", PI, c.theta, 1e-12);
}

#[test]
fn wrap_pi_maps_both_half_turns_to_plus_pi() {
    assert_eq!(wrap_pi(PI), PI);
    assert_eq!(wrap_pi(-PI), PI);
    assert_eq!(wrap_pi(3.0 * PI), PI);
    assert_close(
        "wrapPi(720° + 45°)",
        FRAC_PI_4,
        wrap_pi(radians(765.0)),
        1e-14,
    );
}

#[test]
fn atan2_follows_the_case_table() {
    assert_eq!(atan2(0.0, 0.0), 0.0);
    assert_eq!(atan2(-0.0, 0.0), 0.0);
    assert_eq!(atan2(-0.0, -1.0), PI);
    assert_eq!(atan2(1.0, 0.0), FRAC_PI_2);
    assert_eq!(atan2(-1.0, 0.0), -FRAC_PI_2);
    assert_close("atan2(1, −1)", 0.75 * PI, atan2(1.0, -1.0), 1e-15);
    assert_close("atan2(−1, −1)", -0.75 * PI, atan2(-1.0, -1.0), 1e-15);
}

#[test]
fn slerp_reference_values() {
    let ry = |deg: f64| DQuat::from_rotation_y(radians(deg));
    let half = slerp(DQuat::IDENTITY, ry(90.0), 0.5);
    assert_slice_close(
        "slerp(I, R_y 90°, ½)",
        &[0.9238795, 0.0, 0.3826834, 0.0],
        &to_wxyz(half),
        TABLE_TOL,
    );
    let across = slerp(ry(170.0), ry(-170.0), 0.5);
    assert_quat_close_up_to_sign("slerp(R_y 170°, R_y −170°, ½)", ry(180.0), across, 1e-15);
}

#[test]
fn log_of_heading_90_is_quarter_pi_about_y() {
    let l = log(DQuat::from_rotation_y(FRAC_PI_2));
    assert_slice_close(
        "log(R_y 90°)",
        &[0.0, 0.0, FRAC_PI_4, 0.0],
        &to_wxyz(l),
        1e-15,
    );
}

#[test]
fn tie_120_degrees_about_one_one_one_gives_a_unit_quaternion() {
    let q = DQuat::from_axis_angle(DVec3::ONE.normalize(), radians(120.0));
    let r = quaternion_to_matrix(q);
    let c = quaternion_candidates(r);
    assert_slice_close("w², x², y², z²", &[0.25; 4], &c.squares, 1e-15);
    let back = matrix_to_quaternion(r);
    assert_close("‖q‖", 1.0, back.length(), 1e-15);
    assert_quat_close_up_to_sign("q", q, back, 1e-15);
}

#[test]
fn identity_matrix_gives_identity_quaternion_and_zero_angles() {
    let q = matrix_to_quaternion(DMat3::IDENTITY);
    assert_eq!(to_wxyz(q), [1.0, 0.0, 0.0, 0.0]);
    assert_eq!(matrix_to_euler(DMat3::IDENTITY).to_array(), [0.0, 0.0, 0.0]);
}
