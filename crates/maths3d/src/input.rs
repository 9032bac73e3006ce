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
//!
//! **Units in words.** A word that starts with `deg` (`deg`, `degré`, `degrés`) is the sign
//! `°`; one that starts with `rad` (`rad`, `radian`, `radians`), written after an angle, says
//! it is in radians: `45 deg`, `45 degrés`, `0,5 rad`.
//!
//! **Answers with several numbers** ([`parse_list`], [`parse_quaternion`], [`parse_matrix`],
//! all three through [`parse_values`]): since the comma is the decimal separator, **`;`
//! separates the components**: `(1 ; 2,5 ; −3)`. A comma that looks like a separator
//! (`(1, 2, 3)`, `(1,2)`, `1,2,3`) is [`ParseErrorKind::AmbiguousComma`], never a guess.
//! Brackets `( )` or `[ ]` around the whole answer are optional. In a quaternion's vector part
//! and a matrix row, spaces may separate the components too, as the course prints them:
//! `[0,8224 (0,4397 0,0223 0,3604)]`; there a space always separates (no thousands groups), and
//! ` −0,5` after a component starts the next one (`1 − 2` is still a difference).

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
    /// A unit (`rad`, `deg`…) after a value that is a plain number.
    UnitNotExpected = 15,
    /// A comma where a separator was meant, in a list (`(1, 2, 3)`): `;` separates, the
    /// comma is decimal. Never guessed.
    AmbiguousComma = 16,
    /// An empty component in a list, a quaternion or a matrix (`(1 ; ; 2)`), reported at the
    /// separator that follows it.
    MissingComponent = 17,
    /// A quaternion with other than four components, at the first one too many (or the end).
    QuaternionComponents = 18,
    /// A matrix with other than three rows, at the first row too many (or the end).
    RowCount = 19,
    /// A matrix row with other than three entries, at the first one too many (or the row's end).
    ColumnCount = 20,
    /// A term of `w + xi + yj + zk` written twice, at the second one.
    RepeatedTerm = 21,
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

struct Parser<'a> {
    tokens: &'a [Token],
    pos: usize,
    /// The character count of the text: the position of "the end".
    end: usize,
    depth: u32,
    /// Where the first `°` was typed.
    degree_at: Option<usize>,
    saw_pi: bool,
    /// In a list, a quaternion or a matrix: a comma that looks like a separator is an error.
    list: bool,
    /// Spaces separate values (a matrix row, a quaternion's vector part): no thousands groups,
    /// no product by juxtaposition across a space, and ` −2` after a value starts the next one.
    spaced: bool,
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

/// The words read as a symbol: "pi" π, "sqrt" √; a word that starts with "deg" (`deg`,
/// `degré`, `degrés`) is the sign °, one that starts with "rad" (`rad`, `radian`, `radians`)
/// the radian sign.
const WORDS: [(&[char], char); 4] = [
    (&['p', 'i'], 'π'),
    (&['s', 'q', 'r', 't'], '√'),
    (&['r', 'a', 'd'], RAD),
    (&['d', 'e', 'g'], '°'),
];

/// The symbol the radian words become.
const RAD: char = '㎭';

/// Spaces: every Unicode white space (U+0020, U+00A0, U+202F, U+2009, tabs…).
fn is_space(c: char) -> bool {
    c.is_whitespace()
}

/// The tokens of `text` and its length in characters.
fn tokenize(text: &str) -> (Vec<Token>, usize) {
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
    // words become symbols, at the place of their first letter: "pi" π, "sqrt" √, the degree
    // words °, the radian words ㎭ (U+33AD)
    let word = |i: usize, w: &[char]| {
        // `get`: no slice panic in the wasm
        raw.get(i..i + w.len())
            .is_some_and(|r| r.iter().zip(w).all(|(t, c)| t.c == *c))
    };
    let mut tokens = Vec::with_capacity(raw.len());
    let mut i = 0;
    while i < raw.len() {
        let found = WORDS.iter().find(|(w, _)| word(i, w));
        let (c, mut n) = found.map_or((raw[i].c, 1), |&(w, c)| (c, w.len()));
        if matches!(c, '°' | RAD) {
            // the rest of the word: `degrés`, `radians`
            while raw
                .get(i + n)
                .is_some_and(|t| t.c.is_ascii_lowercase() || t.c == 'é')
            {
                n += 1;
            }
        }
        tokens.push(Token { c, ..raw[i] });
        i += n;
    }
    (tokens, end)
}

impl Parser<'_> {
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
        let at = self.pos;
        self.skip_spaces();
        let here = self.cursor_at();
        self.pos = at; // the cursor stays before the spaces: they may separate values
        here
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
        let at = self.pos;
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            self.pos = at; // as in `here`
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

    /// With spaces separating values: a space, then `+` or `−` right before something, as in
    /// `0,5 −0,5`: the sign of the next value, not a subtraction (`1 − 2` and `1−2` are).
    fn sign_starts_value(&self) -> bool {
        let (j, _) = self.spaces_ahead();
        j > self.pos
            && self.tokens.get(j).is_some_and(|t| matches!(t.c, '+' | '-'))
            && self.tokens.get(j + 1).is_some_and(|t| t.c != ' ')
    }

    /// A second comma in a number, or a comma before a space: in a list, a separator was meant
    /// (see [`parse_list`]); elsewhere, `kind`.
    #[cold]
    fn comma_error<T>(&mut self, kind: ParseErrorKind) -> Result<T, ParseError> {
        let kind = if self.list {
            ParseErrorKind::AmbiguousComma
        } else {
            kind
        };
        err(kind, self.cursor_at())
    }

    /// Where the spaces at the cursor end, and whether one of them is a line break.
    #[inline(never)]
    fn spaces_ahead(&self) -> (usize, bool) {
        let mut j = self.pos;
        let mut newline = false;
        while let Some(t) = self.tokens.get(j).filter(|t| t.c == ' ') {
            newline |= t.typed == '\n';
            j += 1;
        }
        (j, newline)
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
            if self.spaced && self.sign_starts_value() {
                return Ok(v);
            } else if self.eat('+') {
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
            } else if !(self.spaced && self.at_cursor() == Some(' ')) && self.starts_atom() {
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
                Some(' ') if self.spaced => break,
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
                    return self.comma_error(ParseErrorKind::TwoDecimalSeparators);
                }
                Some(',' | '.') => {
                    fractional = true;
                    if self.digit_at(self.pos + 1).is_none() {
                        if self.list && self.tokens.get(self.pos + 1).is_some_and(|t| t.c == ' ') {
                            return self.comma_error(ParseErrorKind::MissingDecimals);
                        }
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

/// How one value is read: a plain number, or an angle whose bare numbers are in a unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Read {
    Number,
    Angle(AngleUnit),
}

/// `tokens` without its leading and trailing spaces.
fn trim(mut t: &[Token]) -> &[Token] {
    while let [first, rest @ ..] = t {
        if first.c != ' ' {
            break;
        }
        t = rest;
    }
    while let [rest @ .., last] = t {
        if last.c != ' ' {
            break;
        }
        t = rest;
    }
    t
}

/// The inside of `t` when the whole of it is one pair `( … )` or `[ … ]`, with the position
/// of the closing one.
fn unwrap(t: &[Token]) -> Option<(&[Token], usize)> {
    let close = match t.first()?.c {
        '(' => ')',
        '[' => ']',
        _ => return None,
    };
    let mut depth = 0;
    for (i, tok) in t.iter().enumerate() {
        depth += match tok.c {
            '(' | '[' => 1,
            ')' | ']' => -1,
            _ => 0,
        };
        if depth == 0 {
            let inner = t.get(1..i).filter(|_| i == t.len() - 1 && tok.c == close);
            return inner.map(|inner| (inner, tok.at));
        }
    }
    None
}

impl<'a> Parser<'a> {
    fn over(tokens: &'a [Token], end: usize, list: bool) -> Parser<'a> {
        Parser {
            tokens,
            pos: 0,
            end,
            depth: 0,
            degree_at: None,
            saw_pi: false,
            list,
            spaced: false,
        }
    }

    /// One value: an expression, maybe followed by a radian word, read as `how`.
    #[inline(never)]
    fn value(&mut self, how: Read) -> Result<f64, ParseError> {
        let start = self.here();
        if self.list && matches!(self.peek(), None | Some(';' | '|' | ')' | ']')) {
            return err(ParseErrorKind::MissingComponent, start);
        }
        self.degree_at = None;
        self.saw_pi = false;
        let v = self.expr()?;
        let rad_at = self.here();
        let rad = self.eat(RAD);
        if !v.is_finite() {
            return err(ParseErrorKind::NotFinite, start);
        }
        match how {
            Read::Number if rad => err(ParseErrorKind::UnitNotExpected, rad_at),
            Read::Number => self.no_degrees(v),
            Read::Angle(_) if rad && self.degree_at.is_some() => {
                err(ParseErrorKind::DegreesAndRadians, start)
            }
            Read::Angle(unit) => {
                let radians =
                    rad || self.degree_at.is_some() || self.saw_pi || unit == AngleUnit::Radians;
                Ok(if radians { v } else { v.to_radians() })
            }
        }
    }

    /// `v`, unless a `°` was read in it.
    fn no_degrees(&self, v: f64) -> Result<f64, ParseError> {
        match self.degree_at {
            Some(at) => err(ParseErrorKind::DegreesNotExpected, at),
            None => Ok(v),
        }
    }

    /// Nothing left but spaces, or the error at what is left.
    #[inline(never)]
    fn finish(&mut self) -> Result<(), ParseError> {
        match self.peek() {
            Some(_) => unexpected(self.tokens[self.pos]),
            None => Ok(()),
        }
    }

    /// The position right at the cursor (a space included), or the end.
    fn cursor_at(&self) -> usize {
        self.tokens.get(self.pos).map_or(self.end, |t| t.at)
    }

    /// After spaces, another value on the same line (spaces separating values).
    #[inline(never)]
    fn more_on_line(&self) -> bool {
        let (j, newline) = self.spaces_ahead();
        j > self.pos
            && !newline
            && self
                .tokens
                .get(j)
                .is_some_and(|t| !matches!(t.c, ';' | '|' | ')' | ']'))
    }

    /// A line break among the spaces at the cursor, and something after them.
    #[inline(never)]
    fn next_line(&self) -> bool {
        let (j, newline) = self.spaces_ahead();
        newline && j < self.tokens.len()
    }

    /// `n` numbers separated by `;` or by spaces, into `out`; another count is `kind`, at the
    /// first number too many or where one is missing.
    #[inline(never)]
    fn numbers(&mut self, out: &mut [f64], kind: ParseErrorKind) -> Result<(), ParseError> {
        self.spaced = true;
        for (i, slot) in out.iter_mut().enumerate() {
            if i > 0 && !self.eat(';') && !self.more_on_line() {
                return err(kind, self.cursor_at());
            }
            *slot = self.value(Read::Number)?;
        }
        if self.eat(';') || self.more_on_line() {
            return err(kind, self.here());
        }
        Ok(())
    }

    /// `w + xi + yj + zk`: terms in any order, each a product (`√2/2 i`) or a unit alone.
    #[inline(never)]
    fn algebraic(&mut self, q: &mut [f64]) -> Result<(), ParseError> {
        let mut seen = 0u32; // bit k: the term of slot k is read; none before the first term
        while self.peek().is_some() {
            let at = self.here();
            let negative = self.eat('-');
            if !(negative || self.eat('+') || seen == 0) {
                self.finish()?;
            }
            self.degree_at = None;
            let c = match self.peek() {
                Some('i' | 'j' | 'k') => 1.0,
                _ => self.term()?,
            };
            let slot = match self.peek() {
                Some(u @ ('i' | 'j' | 'k')) => {
                    self.pos += 1;
                    u as usize - 'h' as usize
                }
                _ => 0,
            };
            if seen >> slot & 1 == 1 {
                return err(ParseErrorKind::RepeatedTerm, at);
            }
            if !c.is_finite() {
                return err(ParseErrorKind::NotFinite, at);
            }
            seen |= 1 << slot;
            let v = self.no_degrees(if negative { -c } else { c })?;
            if let Some(x) = q.get_mut(slot) {
                *x = v;
            }
        }
        Ok(())
    }
}

/// Reads the whole text as one value.
#[inline(never)]
fn whole(text: &str, how: Read) -> Result<f64, ParseError> {
    let v = values(text, Shape::List, Some(how), 0, AngleUnit::Radians)?;
    Ok(v.first().copied().unwrap_or(0.0))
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
    whole(text, Read::Number)
}

/// Reads an angle and returns it in radians. `45°`, `45 deg`, `45 degrés` (also `degré`,
/// `degre`, `degres`) are in degrees: the word is the sign `°`. `π/4`, `0,785 rad` (also
/// `radian`, `radians`, after the expression) are in radians; a bare number is read in
/// `default_unit`.
///
/// ```
/// use maths3d::input::{parse_angle, AngleUnit};
/// use std::f64::consts::FRAC_PI_4;
/// for text in ["45°", "π/4", "pi/4", "0,25π", "45", "45 deg", "45 degrés"] {
///     let a = parse_angle(text, AngleUnit::Degrees).unwrap();
///     assert!((a - FRAC_PI_4).abs() < 1e-15, "{text}");
/// }
/// assert_eq!(parse_angle("1,5 rad", AngleUnit::Degrees).unwrap(), 1.5);
/// ```
pub fn parse_angle(text: &str, default_unit: AngleUnit) -> Result<f64, ParseError> {
    whole(text, Read::Angle(default_unit))
}

/// Reads a list (a vector, a point, a pair or triple of coordinates) written the French way:
/// the components are separated by `;`, since the comma is the decimal separator:
/// `(1 ; 2,5 ; −3)`. Parentheses or brackets around the whole list are optional:
/// `1 ; 2,5 ; −3` and `[1 ; 2,5 ; −3]` read the same. Each component is an expression of the
/// module's grammar (thousands groups included: `(1 000 ; 2)`).
///
/// Component `i` is an angle when bit `i` of `angles` is set (returned in radians, with
/// `45°`, `45 deg`, `π/4`, `0,5 rad`; a bare number in `default_unit`), a plain number
/// otherwise (a `°` or `rad` there is an error).
///
/// **The comma rule.** A comma is never taken as a separator, and a list that looks like it
/// uses one is refused with [`ParseErrorKind::AmbiguousComma`] at the comma, rather than
/// guessed: a comma followed by a space (`(1, 2)`), a second comma in one component
/// (`1,2,3`), or a comma in a bracketed list of one component (`(1,2)`). `(1,5 ; 2)` is fine,
/// and so is `1,5` (the list of one number).
///
/// ```
/// use maths3d::input::{parse_list, AngleUnit, ParseErrorKind};
/// assert_eq!(parse_list("(1 ; 2,5 ; −3)", 0, AngleUnit::Radians).unwrap(), [1.0, 2.5, -3.0]);
/// let polar = parse_list("(2 ; 90°)", 0b10, AngleUnit::Radians).unwrap();
/// assert_eq!(polar, [2.0, std::f64::consts::FRAC_PI_2]);
/// let e = parse_list("(1, 2, 3)", 0, AngleUnit::Radians).unwrap_err();
/// assert_eq!((e.kind, e.position), (ParseErrorKind::AmbiguousComma, 2));
/// ```
pub fn parse_list(
    text: &str,
    angles: u32,
    default_unit: AngleUnit,
) -> Result<Vec<f64>, ParseError> {
    parse_values(text, Shape::List, angles, default_unit)
}

/// Reads a quaternion, returned as `[w, x, y, z]`, in any of the course's three ways:
/// - `[w (x y z)]`, as the course prints it: `[0,8224 (0,4397 0,0223 0,3604)]`;
/// - `[w ; x ; y ; z]` (or `[w x y z]`);
/// - `w + xi + yj + zk`: terms in any order, a missing term is 0, `i` alone is 1, `−i` is −1,
///   a coefficient is a product written before its unit (`√2/2 i`, `0,5j`, `(1+√3)/4 k`).
///
/// The outer brackets are optional, and the comma rule of [`parse_list`] holds. Where spaces
/// separate the components, a component has no space inside, except around an operator
/// (`1 − 2`): `0,5 −0,5` is two components, `1 000` too. A term given twice is
/// [`ParseErrorKind::RepeatedTerm`]; a count other than four is
/// [`ParseErrorKind::QuaternionComponents`].
///
/// ```
/// use maths3d::input::parse_quaternion;
/// assert_eq!(parse_quaternion("[0,5 (0,5 −0,5 0,5)]").unwrap(), [0.5, 0.5, -0.5, 0.5]);
/// assert_eq!(parse_quaternion("[1 ; 0 ; 0 ; 0]").unwrap(), [1.0, 0.0, 0.0, 0.0]);
/// assert_eq!(parse_quaternion("k − 2 + i").unwrap(), [-2.0, 1.0, 0.0, 1.0]);
/// ```
pub fn parse_quaternion(text: &str) -> Result<[f64; 4], ParseError> {
    let v = parse_values(text, Shape::Quaternion, 0, AngleUnit::Radians)?;
    Ok([v[0], v[1], v[2], v[3]])
}

/// Reads a 3×3 matrix, returned row-major `[m11, m12, m13, m21, …, m33]`: three rows, on
/// three lines or separated by `|`, each of three entries separated by `;` or by spaces
/// (as in a quaternion, see [`parse_quaternion`]). Brackets around the whole are optional;
/// empty lines are ignored. A count other than three is [`ParseErrorKind::RowCount`] or
/// [`ParseErrorKind::ColumnCount`].
///
/// ```
/// use maths3d::input::parse_matrix;
/// let m = parse_matrix("0 0 −1\n0 1 0\n1 0 0").unwrap();
/// assert_eq!(m, [0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0]);
/// assert_eq!(parse_matrix("[1 ; 0 ; 0 | 0 ; 1 ; 0 | 0 ; 0 ; 1]").unwrap()[4], 1.0);
/// ```
pub fn parse_matrix(text: &str) -> Result<[f64; 9], ParseError> {
    let v = parse_values(text, Shape::Matrix, 0, AngleUnit::Radians)?;
    let mut m = [0.0; 9];
    m.copy_from_slice(&v);
    Ok(m)
}

/// What [`parse_values`] reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A list, as [`parse_list`] reads it.
    List = 0,
    /// A quaternion `[w, x, y, z]`, as [`parse_quaternion`] reads it.
    Quaternion = 4,
    /// A 3×3 matrix, row-major, as [`parse_matrix`] reads it.
    Matrix = 9,
}

/// Reads a list, a quaternion or a matrix (one function for the three keeps the wasm small):
/// [`parse_list`] with `angles` and `default_unit`, [`parse_quaternion`] (4 values) or
/// [`parse_matrix`] (9 values, row-major); `angles` and `default_unit` are ignored for the
/// last two.
pub fn parse_values(
    text: &str,
    shape: Shape,
    angles: u32,
    default_unit: AngleUnit,
) -> Result<Vec<f64>, ParseError> {
    values(text, shape, None, angles, default_unit)
}

/// [`parse_values`], or with `one`, the whole text as one value read so.
fn values(
    text: &str,
    shape: Shape,
    one: Option<Read>,
    angles: u32,
    default_unit: AngleUnit,
) -> Result<Vec<f64>, ParseError> {
    let (tokens, end) = tokenize(text);
    let all = trim(&tokens);
    if all.is_empty() {
        return err(ParseErrorKind::Empty, 0);
    }
    let (inner, bracketed, end) = match unwrap(all).filter(|_| one.is_none()) {
        Some((inner, close)) => (inner, true, close),
        None => (all, false, end),
    };
    let mut p = Parser::over(inner, end, one.is_none());
    let mut out = Vec::with_capacity(9);
    out.resize(shape as usize, 0.0);
    match shape {
        Shape::List if one.is_some() => out.push(p.value(one.unwrap_or(Read::Number))?),
        Shape::List => p.list(angles, default_unit, &mut out)?,
        Shape::Quaternion if inner.iter().any(|t| matches!(t.c, 'i' | 'j' | 'k')) => {
            p.algebraic(&mut out)?
        }
        Shape::Quaternion => p.quaternion(&mut out)?,
        Shape::Matrix => p.matrix(&mut out)?,
    }
    p.finish()?;
    // `(1,5)`: a pair written with a comma, or one number in brackets? Not guessed.
    match inner.iter().find(|t| t.c == ',') {
        Some(comma) if bracketed && out.len() == 1 => err(ParseErrorKind::AmbiguousComma, comma.at),
        _ => Ok(out),
    }
}

impl Parser<'_> {
    /// The components of a list, separated by `;`.
    fn list(&mut self, angles: u32, unit: AngleUnit, out: &mut Vec<f64>) -> Result<(), ParseError> {
        loop {
            let i = out.len();
            let angle = i < 32 && angles >> i & 1 == 1;
            let how = if angle {
                Read::Angle(unit)
            } else {
                Read::Number
            };
            out.push(self.value(how)?);
            if !self.eat(';') {
                return Ok(());
            }
        }
    }

    /// `w (x y z)`, `w ; x ; y ; z` or `w x y z` into `q`.
    fn quaternion(&mut self, q: &mut [f64]) -> Result<(), ParseError> {
        self.spaced = true;
        q[0] = self.value(Read::Number)?;
        let spaced = self.more_on_line();
        let open = self.eat('(');
        if !(open || spaced || self.eat(';')) {
            return err(ParseErrorKind::QuaternionComponents, self.cursor_at());
        }
        let vector = q.get_mut(1..).unwrap_or_default();
        self.numbers(vector, ParseErrorKind::QuaternionComponents)?;
        if open && !self.eat(')') {
            return err(ParseErrorKind::UnclosedParenthesis, self.here());
        }
        Ok(())
    }

    /// Three rows of three entries into `m`.
    fn matrix(&mut self, m: &mut [f64]) -> Result<(), ParseError> {
        for (row, entries) in m.chunks_exact_mut(3).enumerate() {
            if row > 0 && !(self.next_line() || self.eat('|')) {
                return err(ParseErrorKind::RowCount, self.cursor_at());
            }
            self.numbers(entries, ParseErrorKind::ColumnCount)?;
        }
        if self.next_line() || self.eat('|') {
            return err(ParseErrorKind::RowCount, self.here());
        }
        Ok(())
    }
}
