//! Tier 2: agreement between paths. Two independent routes to the same object must meet.

mod common;
use common::*;

use glam::{DMat3, DQuat, DVec3};
use maths3d::conversions::*;
use maths3d::euler::Euler;
use maths3d::interpolation::{nlerp, slerp, Arc};
use maths3d::matrix::{bank, course_rows, heading, pitch};
use maths3d::quaternion::{self as quat, from_wxyz, pow};
use maths3d::three::{to_three_matrix, to_three_quaternion};

/// A deterministic spread of triples, poles and half turns included.
fn triples() -> Vec<Euler> {
    let angles = [
        -180.0, -135.0, -90.0, -45.0, -10.0, 0.0, 20.0, 60.0, 90.0, 150.0, 180.0,
    ];
    let mut out = Vec::new();
    for h in angles {
        for p in angles {
            for b in angles {
                out.push(Euler::from_degrees(h, p, b));
            }
        }
    }
    out
}

/// The deck's closed form of B·P·H, entry by entry (course rows).
fn bph_closed_form(e: Euler) -> [[f64; 3]; 3] {
    let (sh, ch) = e.h.sin_cos();
    let (sp, cp) = e.p.sin_cos();
    let (sb, cb) = e.b.sin_cos();
    [
        [ch * cb + sh * sp * sb, sb * cp, -sh * cb + ch * sp * sb],
        [-ch * sb + sh * sp * cb, cb * cp, sb * sh + ch * sp * cb],
        [sh * cp, -sp, ch * cp],
    ]
}

/// The deck's closed form of q = h·p·b (half angles).
fn hpb_closed_form(e: Euler) -> [f64; 4] {
    let (sh, ch) = (0.5 * e.h).sin_cos();
    let (sp, cp) = (0.5 * e.p).sin_cos();
    let (sb, cb) = (0.5 * e.b).sin_cos();
    [
        ch * cp * cb + sh * sp * sb,
        ch * sp * cb + sh * cp * sb,
        sh * cp * cb - ch * sp * sb,
        ch * cp * sb - sh * sp * cb,
    ]
}

#[test]
fn euler_to_matrix_equals_the_closed_form_of_bph() {
    for e in triples() {
        let got = course_rows(euler_to_matrix(e));
        assert_slice_close(
            &format!("{:?}", e.to_degrees()),
            bph_closed_form(e).as_flattened(),
            got.as_flattened(),
            1e-15,
        );
    }
}

#[test]
fn euler_to_matrix_is_the_product_of_b_then_p_then_h_for_row_vectors() {
    for e in triples() {
        // v·B·P·H for row vectors is H·P·B·v for glam's column vectors
        let product = heading(e.h) * pitch(e.p) * bank(e.b);
        assert_mat_close(
            &format!("{:?}", e.to_degrees()),
            product,
            euler_to_matrix(e),
            1e-15,
        );
    }
}

#[test]
fn euler_to_quaternion_equals_the_closed_form_and_the_hamilton_product() {
    for e in triples() {
        let q = euler_to_quaternion(e);
        assert_slice_close("closed form", &hpb_closed_form(e), &quat::to_wxyz(q), 1e-15);
        let h = DQuat::from_rotation_y(e.h);
        let p = DQuat::from_rotation_x(e.p);
        let b = DQuat::from_rotation_z(e.b);
        let product = quat::multiply(quat::multiply(h, p), b);
        assert_slice_close("h·p·b", &quat::to_wxyz(product), &quat::to_wxyz(q), 1e-15);
    }
}

#[test]
fn euler_to_matrix_equals_euler_to_quaternion_to_matrix() {
    for e in triples() {
        let direct = euler_to_matrix(e);
        let via_q = quaternion_to_matrix(euler_to_quaternion(e));
        assert_mat_close(&format!("{:?}", e.to_degrees()), direct, via_q, 1e-15);
    }
}

#[test]
fn matrix_to_quaternion_inverts_quaternion_to_matrix() {
    for e in triples() {
        let q = euler_to_quaternion(e);
        let back = matrix_to_quaternion(quaternion_to_matrix(q));
        assert_quat_close_up_to_sign(&format!("{:?}", e.to_degrees()), q, back, 1e-15);
    }
}

#[test]
fn matrix_and_quaternion_routes_to_euler_give_the_same_orientation() {
    for e in triples() {
        let r = euler_to_matrix(e);
        let from_m = euler_to_matrix(matrix_to_euler(r));
        let from_q = euler_to_matrix(quaternion_to_euler(euler_to_quaternion(e)));
        assert_mat_close("via matrix", r, from_m, 1e-14);
        assert_mat_close("via quaternion", r, from_q, 1e-14);
    }
}

#[test]
fn rotate_vector_equals_v_times_m() {
    let v = DVec3::new(0.3, -1.2, 2.5);
    for e in triples() {
        let q = euler_to_quaternion(e);
        let m = course_rows(euler_to_matrix(e));
        // v · M, written out for row vectors
        let v_m = DVec3::new(
            v.x * m[0][0] + v.y * m[1][0] + v.z * m[2][0],
            v.x * m[0][1] + v.y * m[1][1] + v.z * m[2][1],
            v.x * m[0][2] + v.y * m[1][2] + v.z * m[2][2],
        );
        let got = quat::rotate_vector(q, v);
        assert_slice_close("q v q⁻¹ vs v·M", &v_m.to_array(), &got.to_array(), 1e-14);
        // and q [0 v] q⁻¹ literally, with Hamilton products
        let pv = DQuat::from_xyzw(v.x, v.y, v.z, 0.0);
        let lit = quat::multiply(quat::multiply(q, pv), quat::inverse(q));
        assert_slice_close("q [0 v] q⁻¹", &v_m.to_array(), &lit.xyz().to_array(), 1e-14);
    }
}

#[test]
fn product_ba_rotates_by_a_then_b() {
    let es = triples();
    let v = DVec3::new(1.0, 2.0, 3.0);
    for w in es.windows(2).step_by(17) {
        let (a, b) = (euler_to_quaternion(w[0]), euler_to_quaternion(w[1]));
        let twice = quat::rotate_vector(b, quat::rotate_vector(a, v));
        let once = quat::rotate_vector(quat::multiply(b, a), v);
        assert_slice_close(
            "b(a v a⁻¹)b⁻¹ = (ba) v (ba)⁻¹",
            &twice.to_array(),
            &once.to_array(),
            1e-14,
        );
    }
}

#[test]
fn slerp_equals_the_algebraic_form_q1_q0_inverse_to_the_t_times_q0() {
    let es = triples();
    for w in es.windows(2).step_by(7) {
        let q0 = euler_to_quaternion(w[0]);
        let mut q1 = euler_to_quaternion(w[1]);
        if q0.dot(q1) < 0.0 {
            q1 = -q1; // the algebraic form takes the short way when q0 · q1 ≥ 0
        }
        for t in [-0.5, 0.0, 0.25, 0.5, 0.9, 1.0, 1.5] {
            let algebraic = quat::multiply(pow(quat::difference(q0, q1), t), q0);
            let got = slerp(q0, q1, t);
            assert_quat_close_up_to_sign(&format!("t = {t}"), algebraic, got, 1e-13);
        }
    }
}

#[test]
fn slerp_samples_of_an_arc_match_slerp_one_by_one() {
    let q0 = euler_to_quaternion(Euler::from_degrees(10.0, 20.0, 30.0));
    let q1 = euler_to_quaternion(Euler::from_degrees(-120.0, 40.0, 5.0));
    let mut out = vec![0.0; 4 * 11];
    maths3d::batch::slerp_samples(q0, q1, false, false, &mut out);
    for (i, got) in out.chunks_exact(4).enumerate() {
        let t = i as f64 / 10.0;
        let expected = quat::to_wxyz(slerp(q0, q1, t));
        assert_slice_close(&format!("sample {i}"), &expected, got, 1e-15);
    }
    let arc = Arc::new(q0, q1, true);
    let mut long = vec![0.0; 4 * 3];
    maths3d::batch::slerp_samples(q0, q1, true, false, &mut long);
    assert_slice_close(
        "long way middle",
        &quat::to_wxyz(arc.at(0.5)),
        &long[4..8],
        1e-15,
    );
}

#[test]
fn nlerp_samples_equal_the_scalar_nlerp_bit_for_bit_and_are_unit() {
    // a pair whose dot product is negative, so that the sign of q1 is flipped, and a plain one
    let pairs = [
        (
            Euler::from_degrees(170.0, 0.0, 0.0),
            Euler::from_degrees(-170.0, 0.0, 0.0),
        ),
        (
            Euler::from_degrees(10.0, 20.0, 30.0),
            Euler::from_degrees(-120.0, 40.0, 5.0),
        ),
    ];
    for (e0, e1) in pairs {
        let (q0, q1) = (euler_to_quaternion(e0), euler_to_quaternion(e1));
        let mut out = vec![0.0; 4 * 101];
        maths3d::batch::slerp_samples(q0, q1, false, true, &mut out);
        for (i, got) in out.chunks_exact(4).enumerate() {
            // the batch's own t, i · (1 / (n − 1)), which may differ from i / (n − 1) by an ulp
            let t = i as f64 * (1.0 / 100.0);
            let expected = quat::to_wxyz(nlerp(q0, q1, t));
            assert_eq!(
                expected,
                [got[0], got[1], got[2], got[3]],
                "sample {i} (t = {t}): expected {expected:?}, got {got:?}"
            );
            let norm = got.iter().map(|c| c * c).sum::<f64>().sqrt();
            assert!(
                (norm - 1.0).abs() < 1e-15,
                "sample {i}: norm {norm}, expected 1"
            );
        }
    }
}

#[test]
fn nlerp_samples_of_a_quarter_turn_match_reference_values() {
    // identity to heading 90°, 5 samples: t = ¼ gives normalize([¾ + ¼ cos 45°, (0, ¼ sin 45°, 0)]),
    // [0.9822903, 0, 0.1873656, 0] (w = (3 + √2/2) / √(10 + 3√2)), a rotation of 21.598°,
    // the middle is slerp's heading 45°, [cos 22.5°, (0, sin 22.5°, 0)]
    let q1 = euler_to_quaternion(Euler::from_degrees(90.0, 0.0, 0.0));
    let mut out = vec![0.0; 4 * 5];
    maths3d::batch::slerp_samples(DQuat::IDENTITY, q1, false, true, &mut out);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let w = (3.0 + s) / (10.0 + 6.0 * s).sqrt();
    let y = s / (10.0 + 6.0 * s).sqrt();
    assert_slice_close("t = 1/4", &[w, 0.0, y, 0.0], &out[4..8], 1e-15);
    assert!((w - 0.982_290_26).abs() < 1e-8, "w at t = 1/4: {w}");
    let c = 22.5f64.to_radians();
    assert_slice_close("t = 1/2", &[c.cos(), 0.0, c.sin(), 0.0], &out[8..12], 1e-15);
    assert_slice_close("t = 1", &quat::to_wxyz(q1), &out[16..20], 1e-15);
    // the rotation at t = 1/4 is less than slerp's 22.5°: nlerp is slow near its ends
    let angle = 2.0 * out[4].acos();
    assert!(
        angle < 22.5f64.to_radians(),
        "nlerp at t = 1/4 turned {}°, expected less than 22.5°",
        angle.to_degrees()
    );
}

#[test]
fn three_matrix_twin_agrees_with_three_quaternion() {
    for e in triples() {
        let q = euler_to_quaternion(e);
        let [x, y, z, w] = to_three_quaternion(q);
        let from_q = DMat3::from_quat(DQuat::from_xyzw(x, y, z, w));
        let e16 = to_three_matrix(quaternion_to_matrix(q));
        let m3 = DMat3::from_cols_array(&[
            e16[0], e16[1], e16[2], e16[4], e16[5], e16[6], e16[8], e16[9], e16[10],
        ]);
        assert_mat_close("S R S", from_q, m3, 4e-15);
    }
}

#[test]
fn three_quaternion_draws_the_course_frame() {
    // heading +90°: three.js's forward (0, 0, −1) (the course's +z) turns to +x
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let [x, y, z, w] = to_three_quaternion(from_wxyz([s, 0.0, s, 0.0]));
    let fwd = DQuat::from_xyzw(x, y, z, w) * DVec3::new(0.0, 0.0, -1.0);
    assert_slice_close("heading +90°", &[1.0, 0.0, 0.0], &fwd.to_array(), 1e-15);
    // pitch +90°: to −y
    let [x, y, z, w] = to_three_quaternion(from_wxyz([s, s, 0.0, 0.0]));
    let fwd = DQuat::from_xyzw(x, y, z, w) * DVec3::new(0.0, 0.0, -1.0);
    assert_slice_close("pitch +90°", &[0.0, -1.0, 0.0], &fwd.to_array(), 1e-15);
}
