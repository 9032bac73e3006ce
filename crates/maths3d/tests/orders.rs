//! The other Euler conventions (`maths3d::orders`): for each of the twelve Tait–Bryan orders,
//! 10,000 cases that over-sample each order's poles, in the three frames; angles → rotation →
//! angles → rotation agrees to 1e-9, and the angles agree with glam's own `to_euler`.

mod common;
use common::*;

use glam::{DMat3, DQuat, EulerRot};
use maths3d::conversions::{euler_to_quaternion, matrix_to_quaternion};
use maths3d::orders::{quaternion_to_euler_order, Frame, Order};
use maths3d::Euler;
use proptest::prelude::*;
use proptest::sample::select;
use std::f64::consts::{FRAC_PI_2, PI};

/// The twelve orders as (axes, extrinsic, glam's name for them).
const ORDERS: [([usize; 3], bool, EulerRot); 12] = [
    ([0, 1, 2], false, EulerRot::XYZ),
    ([0, 2, 1], false, EulerRot::XZY),
    ([1, 0, 2], false, EulerRot::YXZ),
    ([1, 2, 0], false, EulerRot::YZX),
    ([2, 0, 1], false, EulerRot::ZXY),
    ([2, 1, 0], false, EulerRot::ZYX),
    ([0, 1, 2], true, EulerRot::XYZEx),
    ([0, 2, 1], true, EulerRot::XZYEx),
    ([1, 0, 2], true, EulerRot::YXZEx),
    ([1, 2, 0], true, EulerRot::YZXEx),
    ([2, 0, 1], true, EulerRot::ZXYEx),
    ([2, 1, 0], true, EulerRot::ZYXEx),
];

/// The matrix P taking the course's coordinates to the frame's (columns = images of x, y, z),
/// written from the frames' definitions, not from the code under test.
fn frame_matrix(f: Frame) -> DMat3 {
    match f {
        Frame::Course => DMat3::IDENTITY,
        Frame::YUpRight => DMat3::from_diagonal(glam::DVec3::new(1.0, 1.0, -1.0)),
        Frame::ZUpRight => DMat3::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0]),
    }
}

/// The rotation R_f (column vectors, in the frame f) of glam's angles, seen in the course's
/// frame: Pᵀ R_f P, as a quaternion through the largest-component method.
fn course_quaternion(f: Frame, rot: EulerRot, a: [f64; 3]) -> DQuat {
    let p = frame_matrix(f);
    let r_f = DMat3::from_euler(rot, a[0], a[1], a[2]);
    matrix_to_quaternion(p.transpose() * r_f * p)
}

/// The outer angles anywhere, the middle one at, near and beyond its poles most of the time.
fn angles() -> impl Strategy<Value = [f64; 3]> {
    let outer = prop_oneof![
        4 => -PI..PI,
        1 => select(vec![0.0, PI, -PI, FRAC_PI_2, -FRAC_PI_2]),
    ];
    let middle = prop_oneof![
        3 => -FRAC_PI_2..FRAC_PI_2,
        1 => select(vec![FRAC_PI_2, -FRAC_PI_2]),
        3 => (1i32..=15, any::<bool>(), any::<bool>()).prop_map(|(k, north, inside)| {
            let d = 10f64.powi(-k);
            let p = if inside { FRAC_PI_2 - d } else { FRAC_PI_2 + d };
            if north { p } else { -p }
        }),
    ];
    (outer.clone(), middle, outer).prop_map(|(a, b, c)| [a, b, c])
}

fn frame() -> impl Strategy<Value = Frame> {
    select(vec![Frame::Course, Frame::YUpRight, Frame::ZUpRight])
}

/// The difference of two angles as angles (mod 2π), in [0, π].
fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

/// One case: the angles found for the rotation rebuild it to 1e-9 (every matrix entry),
/// the middle angle is in [−π/2, π/2], and away from the pole they are glam's own.
fn check(which: usize, f: Frame, a: [f64; 3]) -> Result<(), TestCaseError> {
    let (axes, extrinsic, rot) = ORDERS[which];
    let q = course_quaternion(f, rot, a);
    let found = quaternion_to_euler_order(q, f, Order { axes, extrinsic });
    let back = course_quaternion(f, rot, found);
    let gap = max_entry_diff(DMat3::from_quat(q), DMat3::from_quat(back));
    prop_assert!(
        gap <= 1e-9,
        "{rot:?} in {f:?}: angles {a:?} → {found:?} rebuild a matrix {gap:e} away (> 1e-9)"
    );
    prop_assert!(
        found[1].abs() <= FRAC_PI_2,
        "{rot:?}: middle angle {} out of [−π/2, π/2]",
        found[1]
    );
    // glam reads its own frame: the rotation R_f, as a quaternion
    let p = frame_matrix(f);
    let r_f = DQuat::from_mat3(&(p * DMat3::from_quat(q) * p.transpose()));
    let (g0, g1, g2) = r_f.to_euler(rot);
    if (FRAC_PI_2 - g1.abs()) > 1e-3 {
        for (i, (m, g)) in found.iter().zip([g0, g1, g2]).enumerate() {
            prop_assert!(
                angle_gap(*m, g) <= 1e-9,
                "{rot:?} in {f:?}: angle {i} is {m}, glam's to_euler gives {g} (angles {a:?})"
            );
        }
    }
    Ok(())
}

macro_rules! order_tests {
    ($($name:ident => $i:expr),* $(,)?) => {
        proptest! {
            #![proptest_config(ProptestConfig::with_cases(10_000))]
            $(
                #[test]
                fn $name(f in frame(), a in angles()) { check($i, f, a)?; }
            )*
        }
    };
}

order_tests! {
    intrinsic_xyz_round_trips_and_matches_glam => 0,
    intrinsic_xzy_round_trips_and_matches_glam => 1,
    intrinsic_yxz_round_trips_and_matches_glam => 2,
    intrinsic_yzx_round_trips_and_matches_glam => 3,
    intrinsic_zxy_round_trips_and_matches_glam => 4,
    intrinsic_zyx_round_trips_and_matches_glam => 5,
    extrinsic_xyz_round_trips_and_matches_glam => 6,
    extrinsic_xzy_round_trips_and_matches_glam => 7,
    extrinsic_yxz_round_trips_and_matches_glam => 8,
    extrinsic_yzx_round_trips_and_matches_glam => 9,
    extrinsic_zxy_round_trips_and_matches_glam => 10,
    extrinsic_zyx_round_trips_and_matches_glam => 11,
}

#[test]
fn the_course_order_in_the_course_frame_is_heading_pitch_bank() {
    let e = Euler::from_degrees(30.0, 45.0, 60.0);
    let q = euler_to_quaternion(e);
    let a = quaternion_to_euler_order(
        q,
        Frame::Course,
        Order {
            axes: [1, 0, 2],
            extrinsic: false,
        },
    );
    assert_slice_close("YXZ intrinsic, course frame", &e.to_array(), &a, 1e-14);
    // Unity: Z, then X, then Y about the fixed axes is the same rotation
    let u = quaternion_to_euler_order(
        q,
        Frame::Course,
        Order {
            axes: [2, 0, 1],
            extrinsic: true,
        },
    );
    assert_slice_close("ZXY extrinsic, course frame", &[e.b, e.p, e.h], &u, 1e-14);
}

#[test]
fn three_js_yxz_negates_heading_and_pitch() {
    // course (x, y, z) drawn at three.js's (x, y, −z): heading and pitch change sign, bank does not
    let e = Euler::from_degrees(30.0, 45.0, 60.0);
    let a = quaternion_to_euler_order(
        euler_to_quaternion(e),
        Frame::YUpRight,
        Order {
            axes: [1, 0, 2],
            extrinsic: false,
        },
    );
    assert_slice_close("three.js 'YXZ' as (y, x, z)", &[-e.h, -e.p, e.b], &a, 1e-14);
}

#[test]
fn heading_90_in_blender_is_minus_90_about_z() {
    // Blender: z up, y forward; the course's heading (about up, nose toward +x) turns
    // Blender's +y toward +x, that is −90° about Blender's z
    let q = euler_to_quaternion(Euler::from_degrees(90.0, 0.0, 0.0));
    let a = quaternion_to_euler_order(
        q,
        Frame::ZUpRight,
        Order {
            axes: [0, 1, 2],
            extrinsic: true,
        },
    );
    assert_slice_close("Blender 'XYZ'", &[0.0, 0.0, -FRAC_PI_2], &a, 1e-14);
}
