//! Reading numbers the way a French student writes them: `1,5`, `−0,25`, `√2/2`, `π/4`,
//! `2π/3`, `45°`, `1 000`, `(1+√3)/2`. The grammar:
//!
//! ```text
//! expr     := term (('+' | '-') term)*
//! term     := unary (('*' | '×' | '·' | '/' | '÷') unary | postfix)*  — juxtaposition multiplies
//! unary    := ('-' | '+') unary | postfix
//! postfix  := power '°'?                        — 10^2° is (10²)°
//! power    := atom ('^' exponent)?
//! exponent := ('-' | '+') exponent | atom ('^' exponent)?   — whole, no degrees; 2^3^2 = 2⁹
//! atom     := number | 'π' | '√' unary | '(' expr ')'     — "pi" reads as π, "sqrt" as √
//! number   := group (' ' digit digit digit)* ((',' | '.') digits)?
//! group    := digits, of 1 to 3 digits when a space follows
//! ```
//!
//! **Spaces.** Between the parts of an expression a space (also a no-break or narrow no-break
//! one, any Unicode white space) is ignored: `2 π`, `1 + √ 2`. Inside a number a space only
//! groups thousands, before exactly three digits, in the integer part: `1 000`, `12 345,5`,
//! `1 000 000` are fine; `1 00`, `1 2 3`, `1000 000` and `1,5 2` are errors
//! ([`ParseErrorKind::SpaceInNumber`]), never a silent product or concatenation. Between two
//! digits, the only white space allowed is exactly one space character (any one of them) before
//! exactly three digits: any other run of white space between two digits (`1  000`, `1 \u{a0}000`,
//! `1  2`) is [`ParseErrorKind::SpaceInNumber`], at the run's first character. Between a digit
//! and anything else (an operator, `π`, `√`, a parenthesis) spaces stay free: `2  π`, `1  + 2`.
//!
//! **Positions** count characters of the text as typed, from 0, spaces included. Any other
//! invisible character (zero-width space U+200B, soft hyphen U+00AD, BOM U+FEFF, control
//! characters) is [`ParseErrorKind::Unexpected`], reported with the character so that the
//! message can name it. Nesting (parentheses, signs, √, exponents) is limited to
//! [`MAX_DEPTH`] levels ([`ParseErrorKind::TooDeep`]), so that no text overflows the stack.
//! The wasm layer words the errors in French.

use core::f64::consts::PI;

/// The deepest nesting of parentheses, unary signs, square roots and exponents accepted.
pub const MAX_DEPTH: u32 = 64;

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
    /// A space between digits that does not group thousands (`1 00`, `1 2 3`, `1,5 2`); the
    /// error carries the space found.
    SpaceInNumber = 13,
    /// More than [`MAX_DEPTH`] nested parentheses, signs, square roots or exponents.
    TooDeep = 14,
}

/// Why a text is not a number: the kind, the position (in characters of the text as typed,
/// from 0, spaces included) where reading stopped, and the character found there for
/// [`ParseErrorKind::Unexpected`] and [`ParseErrorKind::SpaceInNumber`].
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

/// A character of the text, normalized (`−` → `-`, lower case, "pi" → π…), with where it
/// was typed and what was typed there. Spaces stay in the stream as `' '`.
#[derive(Clone, Copy)]
struct Token {
    c: char,
    typed: char,
    at: usize,
}

struct Parser {
    tokens: Vec<Token>,
    pos: usize,
    /// The character count of the text: the position of "the end".
    end: usize,
    depth: u32,
    /// Where the first `°` was typed.
    degree_at: Option<usize>,
    saw_pi: bool,
}

fn err<T>(kind: ParseErrorKind, position: usize) -> Result<T, ParseError> {
    Err(ParseError {
        kind,
        position,
        found: None,
    })
}

fn unexpected<T>(t: Token) -> Result<T, ParseError> {
    Err(ParseError {
        kind: ParseErrorKind::Unexpected,
        position: t.at,
        found: Some(t.typed),
    })
}

/// Spaces: every Unicode white space (U+0020, U+00A0, U+202F, U+2009, tabs…).
fn is_space(c: char) -> bool {
    c.is_whitespace()
}

impl Parser {
    fn new(text: &str) -> Parser {
        let mut raw: Vec<Token> = Vec::with_capacity(text.len());
        let mut end = 0;
        for (at, typed) in text.chars().enumerate() {
            end = at + 1;
            let c = match typed {
                c if is_space(c) => ' ',
                '−' | '–' | '—' => '-',
                'º' => '°',
                'Π' => 'π',
                '∙' | '⋅' => '·',
                c => c.to_ascii_lowercase(),
            };
            raw.push(Token { c, typed, at });
        }
        // the words "pi" and "sqrt" become the symbols π and √, at the place of their first letter
        let word = |i: usize, w: &[char]| {
            raw.len() >= i + w.len() && raw[i..i + w.len()].iter().zip(w).all(|(t, c)| t.c == *c)
        };
        let mut tokens = Vec::with_capacity(raw.len());
        let mut i = 0;
        while i < raw.len() {
            if word(i, &['p', 'i']) {
                tokens.push(Token { c: 'π', ..raw[i] });
                i += 2;
            } else if word(i, &['s', 'q', 'r', 't']) {
                tokens.push(Token { c: '√', ..raw[i] });
                i += 4;
            } else {
                tokens.push(raw[i]);
                i += 1;
            }
        }
        Parser {
            tokens,
            pos: 0,
            end,
            depth: 0,
            degree_at: None,
            saw_pi: false,
        }
    }

    #[inline(never)] // called everywhere: one copy keeps the wasm small
    fn skip_spaces(&mut self) {
        while self.tokens.get(self.pos).is_some_and(|t| t.c == ' ') {
            self.pos += 1;
        }
    }

    /// The next character that is not a space.
    #[inline(never)]
    fn peek(&mut self) -> Option<char> {
        self.skip_spaces();
        self.tokens.get(self.pos).map(|t| t.c)
    }

    /// The position of the next character that is not a space (or the end).
    #[inline(never)]
    fn here(&mut self) -> usize {
        self.skip_spaces();
        self.tokens.get(self.pos).map_or(self.end, |t| t.at)
    }

    /// The character right at the cursor, spaces included.
    fn at_cursor(&self) -> Option<char> {
        self.tokens.get(self.pos).map(|t| t.c)
    }

    fn digit_at(&self, i: usize) -> Option<u32> {
        self.tokens.get(i).and_then(|t| t.c.to_digit(10))
    }

    #[inline(never)]
    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    /// One level deeper (a parenthesis, a sign, a root, an exponent), or `TooDeep`.
    #[inline(never)]
    fn descend(&mut self, at: usize) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return err(ParseErrorKind::TooDeep, at);
        }
        Ok(())
    }

    fn starts_atom(&mut self) -> bool {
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
                let at = self.here();
                let d = self.unary()?;
                if d == 0.0 {
                    return err(ParseErrorKind::DivisionByZero, at);
                }
                v /= d;
            } else if self.starts_atom() {
                v *= self.postfix()?;
            } else {
                return Ok(v);
            }
        }
    }

    fn unary(&mut self) -> Result<f64, ParseError> {
        let at = self.here();
        if self.eat('-') {
            self.descend(at)?;
            let v = -self.unary()?;
            self.depth -= 1;
            return Ok(v);
        }
        if self.eat('+') {
            self.descend(at)?;
            let v = self.unary()?;
            self.depth -= 1;
            return Ok(v);
        }
        self.postfix()
    }

    fn postfix(&mut self) -> Result<f64, ParseError> {
        let v = self.power()?;
        let at = self.here();
        if self.eat('°') {
            self.degree_at = self.degree_at.or(Some(at));
            return Ok(v.to_radians());
        }
        Ok(v)
    }

    fn power(&mut self) -> Result<f64, ParseError> {
        let base = self.atom()?;
        if !self.eat('^') {
            return Ok(base);
        }
        let at = self.here();
        let e = self.exponent()?;
        if e.fract() != 0.0 || e.abs() > 64.0 {
            return err(ParseErrorKind::NonIntegerPower, at);
        }
        Ok(base.powi(e as i32))
    }

    /// An exponent: signs, then a power (right-associative: 2^3^2 = 2⁹); never a `°`.
    fn exponent(&mut self) -> Result<f64, ParseError> {
        let at = self.here();
        self.descend(at)?;
        let v = if self.eat('-') {
            -self.exponent()?
        } else if self.eat('+') {
            self.exponent()?
        } else {
            self.power()?
        };
        self.depth -= 1;
        Ok(v)
    }

    fn atom(&mut self) -> Result<f64, ParseError> {
        let at = self.here();
        match self.peek() {
            None => err(ParseErrorKind::MissingNumber, at),
            Some('(') => {
                self.pos += 1;
                self.descend(at)?;
                let v = self.expr()?;
                if !self.eat(')') {
                    return err(ParseErrorKind::UnclosedParenthesis, self.here());
                }
                self.depth -= 1;
                Ok(v)
            }
            Some('π') => {
                self.pos += 1;
                self.saw_pi = true;
                Ok(PI)
            }
            Some('√') => {
                self.pos += 1;
                self.descend(at)?;
                let v = self.unary()?;
                self.depth -= 1;
                self.sqrt(v, at)
            }
            Some(c) if c.is_ascii_digit() => self.number(),
            Some(_) => unexpected(self.tokens[self.pos]),
        }
    }

    fn sqrt(&self, v: f64, at: usize) -> Result<f64, ParseError> {
        if v < 0.0 {
            return err(ParseErrorKind::NegativeSquareRoot, at);
        }
        Ok(v.sqrt())
    }

    fn space_error<T>(&self) -> Result<T, ParseError> {
        let t = self.tokens[self.pos];
        Err(ParseError {
            kind: ParseErrorKind::SpaceInNumber,
            position: t.at,
            found: Some(t.typed),
        })
    }

    /// digits with thousands spaces, then maybe a decimal part, read exactly: up to 18
    /// significant digits go into an integer mantissa, then one multiplication or division by
    /// an exact power of ten. A space followed by a digit must group thousands: after a first
    /// group of 1 to 3 digits, before exactly 3, in the integer part only.
    fn number(&mut self) -> Result<f64, ParseError> {
        let mut mantissa: u64 = 0;
        let mut significant = 0;
        let mut exponent: i32 = 0;
        let mut fractional = false;
        let mut group = 0; // digits since the start or the last space
        loop {
            match self.at_cursor() {
                Some(c @ '0'..='9') => {
                    if significant < 18 {
                        mantissa = mantissa * 10 + (c as u64 - '0' as u64);
                        if mantissa > 0 {
                            significant += 1;
                        }
                        exponent -= fractional as i32;
                    } else {
                        exponent += !fractional as i32;
                    }
                    group += 1;
                }
                Some(' ') => {
                    // the run of spaces ends at j; it is in the number if a digit follows
                    let mut j = self.pos;
                    while self.tokens.get(j).is_some_and(|t| t.c == ' ') {
                        j += 1;
                    }
                    if self.digit_at(j).is_none() {
                        break;
                    }
                    let three = j == self.pos + 1
                        && (1..=3).all(|k| self.digit_at(self.pos + k).is_some())
                        && self.digit_at(self.pos + 4).is_none();
                    if fractional || group > 3 || !three {
                        return self.space_error();
                    }
                    group = 0;
                }
                Some(',' | '.') if fractional => {
                    return err(ParseErrorKind::TwoDecimalSeparators, self.here());
                }
                Some(',' | '.') => {
                    fractional = true;
                    if self.digit_at(self.pos + 1).is_none() {
                        self.pos += 1;
                        return err(ParseErrorKind::MissingDecimals, self.here());
                    }
                }
                _ => break,
            }
            self.pos += 1;
        }
        let scale = (0..exponent.unsigned_abs()).fold(1.0f64, |p, _| p * 10.0);
        let m = mantissa as f64;
        Ok(if exponent >= 0 { m * scale } else { m / scale })
    }
}

/// Parses the whole text; with `allow_rad`, a trailing `rad` is accepted and reported.
fn parse(text: &str, allow_rad: bool) -> Result<(f64, Parser, bool), ParseError> {
    let mut p = Parser::new(text);
    while p.tokens.last().is_some_and(|t| t.c == ' ') {
        p.tokens.pop();
    }
    if p.peek().is_none() {
        return err(ParseErrorKind::Empty, 0);
    }
    let n = p.tokens.len();
    let explicit_rad = allow_rad
        && n > 3
        && p.tokens[n - 3].c == 'r'
        && p.tokens[n - 2].c == 'a'
        && p.tokens[n - 1].c == 'd';
    if explicit_rad {
        p.tokens.truncate(n - 3);
        p.end = p.tokens[n - 4].at + 1;
    }
    let v = p.expr()?;
    if p.peek().is_some() {
        return unexpected(p.tokens[p.pos]);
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
/// assert!(parse_number("1 00").is_err()); // a space groups exactly three digits
/// ```
pub fn parse_number(text: &str) -> Result<f64, ParseError> {
    let (v, p, _) = parse(text, false)?;
    if let Some(at) = p.degree_at {
        return err(ParseErrorKind::DegreesNotExpected, at);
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
    if explicit_rad && p.degree_at.is_some() {
        return err(ParseErrorKind::DegreesAndRadians, 0);
    }
    if p.degree_at.is_some() || p.saw_pi || explicit_rad || default_unit == AngleUnit::Radians {
        Ok(v)
    } else {
        Ok(v.to_radians())
    }
}
