//! The French number parser: reference cases (tier 1) and properties (tier 3) of positions,
//! spaces, the degree sign after a power, invisible characters and the nesting limit.

use maths3d::input::{parse_angle, parse_number, AngleUnit, ParseError, ParseErrorKind, MAX_DEPTH};
use proptest::prelude::*;
use proptest::sample::select;
use std::f64::consts::PI;

#[track_caller]
fn expect_value(text: &str, expected: f64) {
    match parse_number(text) {
        Ok(v) => assert!(
            (v - expected).abs() <= 1e-12 * expected.abs().max(1.0),
            "parseNumber({text:?}): expected {expected}, got {v}, difference {:e}",
            (v - expected).abs()
        ),
        Err(e) => panic!("parseNumber({text:?}): expected {expected}, got {e:?}"),
    }
}

#[track_caller]
fn expect_error(text: &str, kind: ParseErrorKind, position: usize, found: Option<char>) {
    let expected = ParseError {
        kind,
        position,
        found,
    };
    let got = parse_number(text);
    assert_eq!(got, Err(expected), "parseNumber({text:?})");
}

#[test]
fn error_positions_count_the_spaces_typed() {
    use ParseErrorKind::*;
    expect_error("1 + x", Unexpected, 4, Some('x'));
    expect_error("   2 x", Unexpected, 5, Some('x'));
    expect_error("1 000 + (2", UnclosedParenthesis, 10, None);
    expect_error("( 1 +", MissingNumber, 5, None);
    expect_error("1 / 0", DivisionByZero, 4, None);
    expect_error("2 + √ −1", NegativeSquareRoot, 4, None);
    expect_error("1 , ", Unexpected, 2, Some(','));
    expect_error("3 ^ 1,5", NonIntegerPower, 4, None);
    // what the student typed is reported, not its normalized form
    expect_error("2 X", Unexpected, 2, Some('X'));
}

#[test]
fn a_space_groups_thousands_only_before_exactly_three_digits() {
    use ParseErrorKind::SpaceInNumber;
    expect_value("1 000", 1000.0);
    expect_value("12 345,5", 12345.5);
    expect_value("1 000 000", 1e6);
    expect_value("−1 000,25", -1000.25);
    expect_value("1\u{a0}000", 1000.0); // no-break space
    expect_value("1\u{202f}000", 1000.0); // narrow no-break space
    expect_value("2 π", 2.0 * PI); // between the parts of an expression: ignored
    expect_value("1 + 2", 3.0);
    expect_value("1 000 + 2", 1002.0);
    expect_error("1 2 3", SpaceInNumber, 1, Some(' '));
    expect_error("1,5 2", SpaceInNumber, 3, Some(' '));
    expect_error("1 00", SpaceInNumber, 1, Some(' '));
    expect_error("1 0000", SpaceInNumber, 1, Some(' '));
    expect_error("1000 000", SpaceInNumber, 4, Some(' '));
    expect_error("12 345 6", SpaceInNumber, 6, Some(' '));
    expect_error("1\u{a0}2", SpaceInNumber, 1, Some('\u{a0}'));
}

#[test]
fn two_spaces_between_digits_are_an_error_not_a_product() {
    use ParseErrorKind::SpaceInNumber;
    // review: these read as juxtapositions (1 × 000 = 0, 2 × 500…) with no error
    expect_error("1  000", SpaceInNumber, 1, Some(' '));
    expect_error("2  500", SpaceInNumber, 1, Some(' '));
    expect_error("12  345", SpaceInNumber, 2, Some(' '));
    expect_error("1 000  000", SpaceInNumber, 5, Some(' '));
    expect_error("1  2", SpaceInNumber, 1, Some(' '));
    expect_error("1 \u{a0}000", SpaceInNumber, 1, Some(' '));
    expect_error("1\u{202f}\u{202f}000", SpaceInNumber, 1, Some('\u{202f}'));
    expect_error("1,5  2", SpaceInNumber, 3, Some(' '));
    expect_error("1\t\t000", SpaceInNumber, 1, Some('\t'));
    // around operators and symbols, any run of spaces is free
    expect_value("2  π", 2.0 * PI);
    expect_value("1  +  2", 3.0);
    expect_value("1 000  ×  2", 2000.0);
    expect_value("(1 000)  (2)", 2000.0);
    expect_value("  1 000  ", 1000.0);
}

#[test]
fn degrees_not_expected_points_at_the_degree_sign() {
    use ParseErrorKind::DegreesNotExpected;
    expect_error("45°", DegreesNotExpected, 2, None);
    expect_error("10^2°", DegreesNotExpected, 4, None);
    expect_error("1 + 2 °", DegreesNotExpected, 6, None);
    expect_error("1 + 30° + 2°", DegreesNotExpected, 6, None); // the first one
}

#[test]
fn the_degree_sign_applies_to_the_whole_power() {
    let a = parse_angle("10^2°", AngleUnit::Radians).unwrap();
    assert!(
        (a - 100f64.to_radians()).abs() < 1e-15,
        "10^2° = {a}, expected (10²)° = {}",
        100f64.to_radians()
    );
    expect_value("2^-1", 0.5);
    expect_value("2^3^2", 512.0);
    expect_value("-2^2", -4.0);
    expect_value("√2^2", 2.0);
    let a = parse_angle("−3^2 °", AngleUnit::Radians).unwrap();
    assert!((a + 9f64.to_radians()).abs() < 1e-15, "−3^2 ° = {a}");
}

#[test]
fn invisible_characters_are_reported_with_the_character() {
    use ParseErrorKind::Unexpected;
    for c in [
        '\u{200b}', '\u{ad}', '\u{feff}', '\u{1}', '\u{7f}', '\u{200d}', '\u{2060}',
    ] {
        expect_error(&format!("1{c}5"), Unexpected, 1, Some(c));
        expect_error(&format!("{c}15"), Unexpected, 0, Some(c));
    }
}

#[test]
fn nesting_is_limited_so_no_text_overflows_the_stack() {
    use ParseErrorKind::TooDeep;
    let deep = format!("{}1{}", "(".repeat(2200), ")".repeat(2200));
    expect_error(&deep, TooDeep, MAX_DEPTH as usize, None);
    let signs = format!("{}1", "-".repeat(100_000));
    expect_error(&signs, TooDeep, MAX_DEPTH as usize, None);
    let roots = format!("{}4", "√".repeat(1000));
    expect_error(&roots, TooDeep, MAX_DEPTH as usize, None);
    let powers = format!("2{}", "^1".repeat(1000));
    assert_eq!(parse_number(&powers).map_err(|e| e.kind), Err(TooDeep));
    // the limit itself is fine
    let n = MAX_DEPTH as usize;
    expect_value(&format!("{}1{}", "(".repeat(n), ")".repeat(n)), 1.0);
    expect_value(&format!("{}1", "-".repeat(n)), 1.0);
}

/// The pieces of an expression and their value, as the student could type them.
fn piece() -> impl Strategy<Value = &'static str> {
    select(vec![
        "1", "2,5", "π", "√2", "(1+3)", "1 000", "3/4", "2^3", "12 345",
    ])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5_000))]

    #[test]
    fn spaces_between_the_parts_of_an_expression_change_nothing(
        parts in prop::collection::vec((piece(), select(vec!["+", "-", "*", "/", " "])), 1..6),
        pads in prop::collection::vec(select(vec!["", " ", "  ", "\u{a0}", "\u{202f}"]), 12),
    ) {
        let mut tight = String::new();
        let mut spaced = String::new();
        for (i, (p, op)) in parts.iter().enumerate() {
            if i > 0 {
                let op = if *op == " " { "*" } else { op };
                tight.push_str(op);
                spaced.push_str(pads[(2 * i) % 12]);
                spaced.push_str(op);
                spaced.push_str(pads[(2 * i + 1) % 12]);
            }
            tight.push_str(p);
            spaced.push_str(p);
        }
        prop_assert_eq!(parse_number(&tight).map(f64::to_bits), parse_number(&spaced).map(f64::to_bits), "{:?} vs {:?}", tight, spaced);
    }

    #[test]
    fn an_error_points_at_the_character_typed(prefix in "[0-9+ ]{0,6}", bad in select(vec!['x', '#', '\u{200b}', '\u{feff}', '\u{ad}', '?']), suffix in "[0-9 ]{0,4}") {
        let text = format!("{prefix}{bad}{suffix}");
        if let Err(ParseError { kind: ParseErrorKind::Unexpected, position, found }) = parse_number(&text) {
            prop_assert_eq!(text.chars().nth(position), found, "{:?}: position {}", text, position);
        }
        // never accepted: the bad character is not a number
        prop_assert!(parse_number(&text).is_err(), "{:?} was accepted", text);
    }

    #[test]
    fn french_thousands_groups_read_back_and_wrong_groups_are_refused(n in 0u64..1_000_000_000_000, cut in 1usize..4) {
        let digits = n.to_string();
        let mut grouped = String::new();
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i) % 3 == 0 {
                grouped.push('\u{202f}');
            }
            grouped.push(c);
        }
        prop_assert_eq!(parse_number(&grouped), Ok(n as f64), "{:?}", grouped);
        // a space anywhere else between two digits is an error
        if digits.len() > cut && (digits.len() - cut) % 3 != 0 {
            let wrong = format!("{} {}", &digits[..cut], &digits[cut..]);
            prop_assert_eq!(parse_number(&wrong).map_err(|e| e.kind), Err(ParseErrorKind::SpaceInNumber), "{:?}", wrong);
        }
    }
}
