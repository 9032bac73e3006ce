//! The answer parser beyond single numbers: angle units in words, lists, quaternions in the
//! course's three forms and 3×3 matrices: reference tables (French syntax), errors with their
//! positions, and a property that no text makes it panic.

use maths3d::input::{
    parse_angle, parse_list, parse_matrix, parse_number, parse_quaternion, parse_values, AngleUnit,
    ParseErrorKind, Shape,
};
use proptest::prelude::*;
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4, FRAC_PI_6, PI};

const DEG: AngleUnit = AngleUnit::Degrees;
const RAD: AngleUnit = AngleUnit::Radians;

#[track_caller]
fn close(what: &str, got: &[f64], expected: &[f64]) {
    assert_eq!(
        got.len(),
        expected.len(),
        "{what}: expected {expected:?}, got {got:?}"
    );
    for (g, e) in got.iter().zip(expected) {
        assert!(
            (g - e).abs() <= 1e-12,
            "{what}: expected {expected:?}, got {got:?}"
        );
    }
}

#[test]
fn angle_units_written_as_words() {
    for (text, unit, expected) in [
        ("45 deg", RAD, FRAC_PI_4),
        ("45deg", RAD, FRAC_PI_4),
        ("45 degrés", RAD, FRAC_PI_4),
        ("45 degré", RAD, FRAC_PI_4),
        ("45 degres", RAD, FRAC_PI_4),
        ("−90 DEG", RAD, -FRAC_PI_2),
        ("0,5 rad", DEG, 0.5),
        ("0,5 radian", DEG, 0.5),
        ("1,5 radians", DEG, 1.5),
        ("π/4 rad", DEG, FRAC_PI_4),
        ("45", DEG, FRAC_PI_4),
        ("45°", RAD, FRAC_PI_4),
    ] {
        let got = parse_angle(text, unit).unwrap_or_else(|e| panic!("{text:?}: {e:?}"));
        close(text, &[got], &[expected]);
    }
}

#[test]
fn a_unit_where_a_plain_number_is_expected_is_named() {
    let e = parse_number("45 rad").unwrap_err();
    assert_eq!((e.kind, e.position), (ParseErrorKind::UnitNotExpected, 3));
    let e = parse_number("45 deg").unwrap_err();
    assert_eq!(
        (e.kind, e.position),
        (ParseErrorKind::DegreesNotExpected, 3)
    );
    let e = parse_angle("30° rad", DEG).unwrap_err();
    assert_eq!(e.kind, ParseErrorKind::DegreesAndRadians);
}

#[test]
fn lists_read_the_french_way() {
    for (text, angles, unit, expected) in [
        ("(1 ; 2,5 ; −3)", 0, RAD, vec![1.0, 2.5, -3.0]),
        ("1 ; 2,5 ; −3", 0, RAD, vec![1.0, 2.5, -3.0]),
        ("[1;2,5;-3]", 0, RAD, vec![1.0, 2.5, -3.0]),
        (
            "( √2/2 ; −√2/2 )",
            0,
            RAD,
            vec![FRAC_1_SQRT_2, -FRAC_1_SQRT_2],
        ),
        ("(1 000 ; 12 345,5)", 0, RAD, vec![1000.0, 12345.5]),
        ("(1,5 ; 2)", 0, RAD, vec![1.5, 2.0]),
        ("1,5", 0, RAD, vec![1.5]),
        (
            "((1+√3)/2 ; 0)",
            0,
            RAD,
            vec![(1.0 + 3f64.sqrt()) / 2.0, 0.0],
        ),
        ("(2 ; 30°)", 0b10, RAD, vec![2.0, FRAC_PI_6]),
        ("(2 ; 30)", 0b10, DEG, vec![2.0, FRAC_PI_6]),
        ("(2 ; 0,5)", 0b10, RAD, vec![2.0, 0.5]),
        (
            "(30 ; 45 deg ; π/2)",
            0b111,
            DEG,
            vec![FRAC_PI_6, FRAC_PI_4, FRAC_PI_2],
        ),
        ("(180 ; 45 ; 180)", 0b111, DEG, vec![PI, FRAC_PI_4, PI]),
    ] {
        let got = parse_list(text, angles, unit).unwrap_or_else(|e| panic!("{text:?}: {e:?}"));
        close(text, &got, &expected);
    }
}

#[test]
fn a_comma_that_looks_like_a_separator_is_refused_never_guessed() {
    use ParseErrorKind::AmbiguousComma;
    for (text, position) in [
        ("(1, 2, 3)", 2),
        ("(1,2,3)", 4),
        ("(1,2)", 2),
        ("[1,5]", 2),
        ("1, 5", 1),
        ("1,2,3", 3),
        ("(1 ; 2, 3)", 6),
    ] {
        let e = parse_list(text, 0, RAD).unwrap_err();
        assert_eq!((e.kind, e.position), (AmbiguousComma, position), "{text:?}");
    }
}

#[test]
fn list_errors_point_at_the_character() {
    use ParseErrorKind::*;
    for (text, angles, kind, position) in [
        ("", 0, Empty, 0),
        ("(1 ; ; 2)", 0, MissingComponent, 5),
        ("(1 ; 2 ;)", 0, MissingComponent, 8),
        ("()", 0, MissingComponent, 1),
        ("(1 2 ; 3)", 0, SpaceInNumber, 2),
        ("(2° ; 3)", 0, DegreesNotExpected, 2),
        ("(2 ; 3 rad)", 0b1, UnitNotExpected, 7),
        ("(1 ; x)", 0, Unexpected, 5),
        ("(1 ; 2) ; 3", 0, UnclosedParenthesis, 3), // the `(` of the first component
    ] {
        let e = parse_list(text, angles, RAD).unwrap_err();
        assert_eq!((e.kind, e.position), (kind, position), "{text:?}: {e:?}");
    }
}

#[test]
fn quaternions_in_the_course_three_forms() {
    let h = FRAC_1_SQRT_2;
    for (text, expected) in [
        (
            "[0,8224 (0,4397 0,0223 0,3604)]",
            [0.8224, 0.4397, 0.0223, 0.3604],
        ),
        (
            "0,8224 (0,4397 0,0223 0,3604)",
            [0.8224, 0.4397, 0.0223, 0.3604],
        ),
        ("[0,5 (0,5 −0,5 0,5)]", [0.5, 0.5, -0.5, 0.5]),
        ("[√2/2 (0 √2/2 0)]", [h, 0.0, h, 0.0]),
        ("[1 (0 ; 0 ; 0)]", [1.0, 0.0, 0.0, 0.0]),
        ("[0,5 ; −0,5 ; 0,5 ; −0,5]", [0.5, -0.5, 0.5, -0.5]),
        ("1 0 0 0", [1.0, 0.0, 0.0, 0.0]),
        ("1 + 2i + 3j + 4k", [1.0, 2.0, 3.0, 4.0]),
        ("k − 2 + i", [-2.0, 1.0, 0.0, 1.0]),
        ("−i", [0.0, -1.0, 0.0, 0.0]),
        ("j", [0.0, 0.0, 1.0, 0.0]),
        ("√2/2 + √2/2 j", [h, 0.0, h, 0.0]),
        ("0,5 − 0,5i − 0,5j + 0,5k", [0.5, -0.5, -0.5, 0.5]),
        ("1 − 2 i", [1.0, -2.0, 0.0, 0.0]),
        ("(1+√3)/4 k + 1", [1.0, 0.0, 0.0, (1.0 + 3f64.sqrt()) / 4.0]),
        ("[0 + i]", [0.0, 1.0, 0.0, 0.0]),
    ] {
        let got = parse_quaternion(text).unwrap_or_else(|e| panic!("{text:?}: {e:?}"));
        close(text, &got, &expected);
    }
}

#[test]
fn quaternion_errors_point_at_the_character() {
    use ParseErrorKind::*;
    for (text, kind, position) in [
        ("[1 (0 0)]", QuaternionComponents, 7),
        ("[1 (0 0 0 0)]", QuaternionComponents, 10),
        ("(1 2 3)", QuaternionComponents, 6),
        ("[1 ; 0 ; 0]", QuaternionComponents, 10),
        ("[0,5]", QuaternionComponents, 4),
        ("[1, 0, 0, 0]", AmbiguousComma, 2),
        ("1 + i + i", RepeatedTerm, 6),
        ("1 + 2", QuaternionComponents, 5),
        ("2x + i", Unexpected, 1),
        ("i j", Unexpected, 2),
        ("1 + 30° i", DegreesNotExpected, 6),
        ("[1 (0 0 0)", Unexpected, 0), // an unmatched bracket
        ("1 (0 0 0", UnclosedParenthesis, 8),
    ] {
        let e = parse_quaternion(text).unwrap_err();
        assert_eq!((e.kind, e.position), (kind, position), "{text:?}: {e:?}");
    }
}

#[test]
#[allow(clippy::approx_constant)] // the entries as a student types them, to 4 decimals
fn matrices_rows_on_lines_or_between_bars() {
    let id = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    for (text, expected) in [
        (
            "0 0 −1\n0 1 0\n1 0 0",
            [0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0],
        ),
        ("1 ; 0 ; 0 | 0 ; 1 ; 0 | 0 ; 0 ; 1", id),
        ("[1 0 0 | 0 1 0 | 0 0 1]", id),
        ("1 0 0\n\n0 1 0\r\n0 0 1\n", id),
        ("  1 0 0\n  0 1 0\n  0 0 1  ", id),
        (
            "0,7392 0,6124 0,2803\n−0,5732 0,3536 0,7392\n0,3536 −0,7071 0,6124",
            [
                0.7392, 0.6124, 0.2803, -0.5732, 0.3536, 0.7392, 0.3536, -0.7071, 0.6124,
            ],
        ),
        ("√2/2 0 −√2/2 | 0 1 0 | √2/2 0 √2/2", {
            let h = FRAC_1_SQRT_2;
            [h, 0.0, -h, 0.0, 1.0, 0.0, h, 0.0, h]
        }),
    ] {
        let got = parse_matrix(text).unwrap_or_else(|e| panic!("{text:?}: {e:?}"));
        close(text, &got, &expected);
    }
}

#[test]
fn matrix_errors_point_at_the_character() {
    use ParseErrorKind::*;
    for (text, kind, position) in [
        ("1 0 0\n0 1 0", RowCount, 11),
        ("1 0 0 | 0 1 0 | 0 0 1 | 1 1 1", RowCount, 24),
        ("1 0\n0 1 0\n0 0 1", ColumnCount, 3),
        ("1 0 0 0\n0 1 0\n0 0 1", ColumnCount, 6),
        ("1, 0, 0\n0 1 0\n0 0 1", AmbiguousComma, 1),
        ("1 0 0\n0 x 0\n0 0 1", Unexpected, 8),
        ("1 0 0 | | 0 0 1", MissingComponent, 8),
    ] {
        let e = parse_matrix(text).unwrap_err();
        assert_eq!((e.kind, e.position), (kind, position), "{text:?}: {e:?}");
    }
}

#[test]
fn parse_values_is_the_three_readers_in_one() {
    assert_eq!(
        parse_values("(1 ; 2)", Shape::List, 0, RAD).unwrap(),
        [1.0, 2.0]
    );
    assert_eq!(
        parse_values("i", Shape::Quaternion, 0, RAD).unwrap(),
        [0.0, 1.0, 0.0, 0.0]
    );
    assert_eq!(
        parse_values("1 0 0|0 1 0|0 0 1", Shape::Matrix, 0, RAD).unwrap()[8],
        1.0
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    /// Every reader either returns a value or an error whose position is inside the text (or
    /// at its end); none panics, whatever the characters.
    #[test]
    fn no_text_makes_a_reader_panic(text in "[0-9;,()\\[\\]|√π°−+\\-*/^ijkdegradπ\n .xé\u{a0}\u{200b}]{0,40}") {
        let n = text.chars().count();
        for shape in [Shape::List, Shape::Quaternion, Shape::Matrix] {
            if let Err(e) = parse_values(&text, shape, 0b101, DEG) {
                prop_assert!(e.position <= n, "{:?} {:?}: {:?}", text, shape, e);
            }
        }
        let _ = parse_angle(&text, RAD);
    }

    /// A list written with `;` reads back its components, whatever the spaces around.
    #[test]
    fn a_list_reads_back_its_components(xs in prop::collection::vec(-1000i32..1000, 2..6), pad in "[ ]{0,2}") {
        let text = format!("({})", xs.iter().map(|x| format!("{pad}{},5{pad}", x)).collect::<Vec<_>>().join(";"));
        let got = parse_list(&text, 0, RAD).unwrap();
        let expected: Vec<f64> = xs.iter().map(|&x| if x < 0 { x as f64 - 0.5 } else { x as f64 + 0.5 }).collect();
        prop_assert_eq!(got, expected, "{}", text);
    }
}
