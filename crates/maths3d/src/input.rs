//! Reading numbers the way a French student writes them: `1,5`, `−0,25`, `√2/2`, `π/4`,
//! `2π/3`, `45°`, `1 000`, `(1+√3)/2`. The grammar:
//!
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '×' | '·' | '/' | '÷') unary | unary)*   — juxtaposition multiplies
//! unary   := ('-' | '+') unary | power
//! power   := postfix ('^' unary)?                             — whole exponents
//! postfix := atom '°'?
//! atom    := number | 'π' | '√' unary | '(' expr ')'      — "pi" reads as π, "sqrt" as √
//! number  := digits ((',' | '.') digits)?
//! ```
//!
//! Spaces (also no-break ones) are ignored, so `1 000,5` is a thousand and a half. An error
//! says what went wrong and where reading stopped; the wasm layer words it in French.

use core::f64::consts::PI;

/// What went wrong while reading a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParseErrorKind {
    Empty = 1,
    MissingNumber = 2,
    UnclosedParenthesis = 3,
    Unexpected = 4,
    DivisionByZero = 5,
    NegativeSquareRoot = 6,
    MissingDecimals = 7,
    TwoDecimalSeparators = 8,
    NotFinite = 9,
    DegreesNotExpected = 10,
    DegreesAndRadians = 11,
    NonIntegerPower = 12,
}

/// Why a text is not a number: the kind, the position (in characters from 0, spaces removed)
/// where reading stopped, and the character found there for [`ParseErrorKind::Unexpected`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParseError {
    pub kind: ParseErrorKind,
    pub position: usize,
    pub found: Option<char>,
}

/// The unit an angle is read in when the text does not say (no `°`, `rad` or `π`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AngleUnit {
    Degrees,
    Radians,
}

struct Parser {
    chars: Vec<char>,
    pos: usize,
    saw_degree: bool,
    saw_pi: bool,
}

fn err<T>(kind: ParseErrorKind, position: usize) -> Result<T, ParseError> {
    Err(ParseError {
        kind,
        position,
        found: None,
    })
}

fn unexpected<T>(c: char, position: usize) -> Result<T, ParseError> {
    Err(ParseError {
        kind: ParseErrorKind::Unexpected,
        position,
        found: Some(c),
    })
}

impl Parser {
    fn new(text: &str) -> Parser {
        let mut raw = Vec::with_capacity(text.len());
        for c in text.chars() {
            if c.is_whitespace() || c == '\u{202f}' || c == '\u{a0}' {
                continue;
            }
            raw.push(match c {
                '−' | '–' | '—' => '-',
                'º' => '°',
                'Π' => 'π',
                '∙' | '⋅' => '·',
                _ => c.to_ascii_lowercase(),
            });
        }
        // the words "pi" and "sqrt" become the symbols π and √
        let mut chars = Vec::with_capacity(raw.len());
        let mut i = 0;
        while i < raw.len() {
            if raw[i..].starts_with(&['p', 'i']) {
                chars.push('π');
                i += 2;
            } else if raw[i..].starts_with(&['s', 'q', 'r', 't']) {
                chars.push('√');
                i += 4;
            } else {
                chars.push(raw[i]);
                i += 1;
            }
        }
        Parser {
            chars,
            pos: 0,
            saw_degree: false,
            saw_pi: false,
        }
    }

    fn peek(&self) -> Option<char> {
        self.chars.get(self.pos).copied()
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn starts_atom(&self) -> bool {
        match self.peek() {
            Some(c) => c.is_ascii_digit() || matches!(c, 'π' | '√' | '('),
            None => false,
        }
    }

    fn expr(&mut self) -> Result<f64, ParseError> {
        let mut v = self.term()?;
        loop {
            if self.eat('+') {
                v += self.term()?;
            } else if self.eat('-') {
                v -= self.term()?;
            } else {
                return Ok(v);
            }
        }
    }

    fn term(&mut self) -> Result<f64, ParseError> {
        let mut v = self.unary()?;
        loop {
            if self.eat('*') || self.eat('×') || self.eat('·') {
                v *= self.unary()?;
            } else if self.eat('/') || self.eat('÷') {
                let at = self.pos;
                let d = self.unary()?;
                if d == 0.0 {
                    return err(ParseErrorKind::DivisionByZero, at);
                }
                v /= d;
            } else if self.starts_atom() {
                v *= self.power()?;
            } else {
                return Ok(v);
            }
        }
    }

    fn unary(&mut self) -> Result<f64, ParseError> {
        if self.eat('-') {
            return Ok(-self.unary()?);
        }
        if self.eat('+') {
            return self.unary();
        }
        self.power()
    }

    fn power(&mut self) -> Result<f64, ParseError> {
        let base = self.postfix()?;
        if self.eat('^') {
            let at = self.pos;
            let e = self.unary()?;
            if e.fract() != 0.0 || e.abs() > 64.0 {
                return err(ParseErrorKind::NonIntegerPower, at);
            }
            return Ok(base.powi(e as i32));
        }
        Ok(base)
    }

    fn postfix(&mut self) -> Result<f64, ParseError> {
        let v = self.atom()?;
        if self.eat('°') {
            self.saw_degree = true;
            return Ok(v.to_radians());
        }
        Ok(v)
    }

    fn atom(&mut self) -> Result<f64, ParseError> {
        let at = self.pos;
        match self.peek() {
            None => err(ParseErrorKind::MissingNumber, at),
            Some('(') => {
                self.pos += 1;
                let v = self.expr()?;
                if !self.eat(')') {
                    return err(ParseErrorKind::UnclosedParenthesis, self.pos);
                }
                Ok(v)
            }
            Some('π') => {
                self.pos += 1;
                self.saw_pi = true;
                Ok(PI)
            }
            Some('√') => {
                self.pos += 1;
                let v = self.unary()?;
                self.sqrt(v, at)
            }
            Some(c) if c.is_ascii_digit() => self.number(),
            Some(c) => unexpected(c, at),
        }
    }

    fn sqrt(&self, v: f64, at: usize) -> Result<f64, ParseError> {
        if v < 0.0 {
            return err(ParseErrorKind::NegativeSquareRoot, at);
        }
        Ok(v.sqrt())
    }

    /// digits ((',' | '.') digits)?, read exactly: up to 18 significant digits go into an
    /// integer mantissa, then one multiplication or division by an exact power of ten.
    fn number(&mut self) -> Result<f64, ParseError> {
        let mut mantissa: u64 = 0;
        let mut significant = 0;
        let mut exponent: i32 = 0;
        let mut digit = |mantissa: &mut u64, d: u32, fractional: bool| {
            if significant < 18 {
                *mantissa = *mantissa * 10 + d as u64;
                if *mantissa > 0 {
                    significant += 1;
                }
                if fractional {
                    exponent -= 1;
                }
            } else if !fractional {
                exponent += 1;
            }
        };
        while let Some(d) = self.peek().and_then(|c| c.to_digit(10)) {
            digit(&mut mantissa, d, false);
            self.pos += 1;
        }
        if matches!(self.peek(), Some(',') | Some('.')) {
            self.pos += 1;
            let mut decimals = 0;
            while let Some(d) = self.peek().and_then(|c| c.to_digit(10)) {
                digit(&mut mantissa, d, true);
                self.pos += 1;
                decimals += 1;
            }
            if decimals == 0 {
                return err(ParseErrorKind::MissingDecimals, self.pos);
            }
            if matches!(self.peek(), Some(',') | Some('.')) {
                return err(ParseErrorKind::TwoDecimalSeparators, self.pos);
            }
        }
        let scale = (0..exponent.unsigned_abs()).fold(1.0f64, |p, _| p * 10.0);
        let m = mantissa as f64;
        Ok(if exponent >= 0 { m * scale } else { m / scale })
    }
}

/// Parses the whole text; with `allow_rad`, a trailing `rad` is accepted and reported.
fn parse(text: &str, allow_rad: bool) -> Result<(f64, Parser, bool), ParseError> {
    let mut p = Parser::new(text);
    if p.chars.is_empty() {
        return err(ParseErrorKind::Empty, 0);
    }
    let mut explicit_rad = false;
    if allow_rad && p.chars.len() > 3 {
        let n = p.chars.len();
        if p.chars[n - 3..] == ['r', 'a', 'd'] {
            p.chars.truncate(n - 3);
            explicit_rad = true;
        }
    }
    let v = p.expr()?;
    if p.pos < p.chars.len() {
        return unexpected(p.chars[p.pos], p.pos);
    }
    if !v.is_finite() {
        return err(ParseErrorKind::NotFinite, 0);
    }
    Ok((v, p, explicit_rad))
}

/// Reads a number written the French way (see the module's grammar). A `°` is refused: use
/// [`parse_angle`] for angles.
///
/// ```
/// use maths3d::input::parse_number;
/// assert_eq!(parse_number("1,5").unwrap(), 1.5);
/// assert!((parse_number("√2/2").unwrap() - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-16);
/// assert_eq!(parse_number("−1 000,25").unwrap(), -1000.25);
/// assert!(parse_number("1,2,3").is_err());
/// ```
pub fn parse_number(text: &str) -> Result<f64, ParseError> {
    let (v, p, _) = parse(text, false)?;
    if p.saw_degree {
        return err(ParseErrorKind::DegreesNotExpected, 0);
    }
    Ok(v)
}

/// Reads an angle and returns it in radians. `45°` is in degrees, `π/4`, `0,785 rad` are in
/// radians; a bare number is read in `default_unit`.
///
/// ```
/// use maths3d::input::{parse_angle, AngleUnit};
/// use std::f64::consts::FRAC_PI_4;
/// for text in ["45°", "π/4", "pi/4", "0,25π", "45"] {
///     let a = parse_angle(text, AngleUnit::Degrees).unwrap();
///     assert!((a - FRAC_PI_4).abs() < 1e-15, "{text}");
/// }
/// assert_eq!(parse_angle("1,5 rad", AngleUnit::Degrees).unwrap(), 1.5);
/// ```
pub fn parse_angle(text: &str, default_unit: AngleUnit) -> Result<f64, ParseError> {
    let (v, p, explicit_rad) = parse(text, true)?;
    if explicit_rad && p.saw_degree {
        return err(ParseErrorKind::DegreesAndRadians, 0);
    }
    if p.saw_degree || p.saw_pi || explicit_rad || default_unit == AngleUnit::Radians {
        Ok(v)
    } else {
        Ok(v.to_radians())
    }
}
