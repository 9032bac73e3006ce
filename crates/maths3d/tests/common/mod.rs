//! Assertions that print what was expected, what came, and the difference.
#![allow(dead_code)]

use glam::{DMat3, DQuat};
use maths3d::quaternion::to_wxyz;

pub const DEG: f64 = std::f64::consts::PI / 180.0;

pub fn max_entry_diff(a: DMat3, b: DMat3) -> f64 {
    (a - b)
        .to_cols_array()
        .iter()
        .fold(0.0, |m, x| m.max(x.abs()))
}

pub fn quat_diff_up_to_sign(a: DQuat, b: DQuat) -> f64 {
    let plus = (a - b)
        .to_array()
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let minus = (a + b)
        .to_array()
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    plus.min(minus)
}

#[track_caller]
pub fn assert_close(what: &str, expected: f64, actual: f64, tol: f64) {
    let diff = (actual - expected).abs();
    assert!(
        diff <= tol,
        "{what}: expected {expected:e}, got {actual:e}, difference {diff:e} > tolerance {tol:e}"
    );
}

#[track_caller]
pub fn assert_slice_close(what: &str, expected: &[f64], actual: &[f64], tol: f64) {
    assert_eq!(expected.len(), actual.len(), "{what}: lengths differ");
    let diff = expected
        .iter()
        .zip(actual)
        .fold(0.0f64, |m, (e, a)| m.max((e - a).abs()));
    assert!(
        diff <= tol,
        "{what}:\n expected {expected:?}\n got      {actual:?}\n max difference {diff:e} > tolerance {tol:e}"
    );
}

#[track_caller]
pub fn assert_mat_close(what: &str, expected: DMat3, actual: DMat3, tol: f64) {
    assert_slice_close(
        what,
        &expected.to_cols_array(),
        &actual.to_cols_array(),
        tol,
    );
}

#[track_caller]
pub fn assert_quat_close_up_to_sign(what: &str, expected: DQuat, actual: DQuat, tol: f64) {
    let diff = quat_diff_up_to_sign(expected, actual);
    assert!(
        diff <= tol,
        "{what} (q or −q):\n expected {:?}\n got      {:?}\n difference {diff:e} > tolerance {tol:e}",
        to_wxyz(expected),
        to_wxyz(actual)
    );
}
