//! Reading numbers the way a French student writes them: `1,5`, `−0,25`, `√2/2`, `π/4`,
//! `2π/3`, `45°`, `1 000`, `(1+√3)/2`. The grammar:
//!
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '×' | '·' | '/' | '÷') unary | unary)*   — juxtaposition multiplies
//! unary   := ('-' | '+') unary | power
//! power   := postfix ('^' unary)?
//! postfix := atom '°'?
//! atom    := number | 'π' | 'pi' | '√' atom | 'sqrt' '(' expr ')' | '(' expr ')'
//! number  := digits ((',' | '.') digits)?
//! ```
//!
//! Spaces (also no-break ones) are ignored, so `1 000,5` is a thousand and a half. Errors
//! are French sentences that say where reading stopped.

use core::f64::consts::PI;

/// Why a text is not a number, in French, with the character position (from 0) where reading
/// stopped.
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    pub message: String,
    pub position: usize,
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

fn err<T>(message: impl Into<String>, position: usize) -> Result<T, ParseError> {
    Err(ParseError {
        message: message.into(),
        position,
    })
}

impl Parser {
    fn new(text: &str) -> Parser {
        let chars = text
            .chars()
            .filter(|c| !c.is_whitespace() && *c != '\u{202f}' && *c != '\u{a0}')
            .map(|c| match c {
                '−' | '–' | '—' => '-',
                'º' => '°',
                'Π' => 'π',
                '∙' | '⋅' => '·',
                _ => c,
            })
            .collect();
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

    fn eat_word(&mut self, w: &str) -> bool {
        let n = w.chars().count();
        let end = self.pos + n;
        if end <= self.chars.len()
            && self.chars[self.pos..end]
                .iter()
                .map(|c| c.to_ascii_lowercase())
                .eq(w.chars())
        {
            self.pos = end;
            true
        } else {
            false
        }
    }

    fn starts_atom(&self) -> bool {
        match self.peek() {
            Some(c) => c.is_ascii_digit() || matches!(c, 'π' | '√' | '(') || self.word_ahead(),
            None => false,
        }
    }

    fn word_ahead(&self) -> bool {
        let rest: String = self.chars[self.pos..].iter().take(4).collect();
        let rest = rest.to_ascii_lowercase();
        rest.starts_with("pi") || rest.starts_with("sqrt")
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
                    return err("division par zéro", at);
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
            let e = self.unary()?;
            return Ok(base.powf(e));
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
            None => err("il manque un nombre à la fin", at),
            Some('(') => {
                self.pos += 1;
                let v = self.expr()?;
                if !self.eat(')') {
                    return err("une parenthèse ouverte n'est pas refermée", self.pos);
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
                let v = self.atom()?;
                self.sqrt(v, at)
            }
            Some(c) if c.is_ascii_digit() => self.number(),
            Some(_) if self.eat_word("pi") => {
                self.saw_pi = true;
                Ok(PI)
            }
            Some(_) if self.eat_word("sqrt") => {
                if !self.eat('(') {
                    return err(
                        "« sqrt » s'écrit avec des parenthèses, par exemple sqrt(2)",
                        self.pos,
                    );
                }
                let v = self.expr()?;
                if !self.eat(')') {
                    return err("une parenthèse ouverte n'est pas refermée", self.pos);
                }
                self.sqrt(v, at)
            }
            Some(c) => err(format!("le caractère « {c} » n'a pas de sens ici"), at),
        }
    }

    fn sqrt(&self, v: f64, at: usize) -> Result<f64, ParseError> {
        if v < 0.0 {
            return err("la racine carrée d'un nombre négatif n'existe pas", at);
        }
        Ok(v.sqrt())
    }

    fn number(&mut self) -> Result<f64, ParseError> {
        let start = self.pos;
        let mut text = String::new();
        while let Some(c) = self.peek().filter(char::is_ascii_digit) {
            text.push(c);
            self.pos += 1;
        }
        if matches!(self.peek(), Some(',') | Some('.')) {
            self.pos += 1;
            text.push('.');
            let mut decimals = 0;
            while let Some(c) = self.peek().filter(char::is_ascii_digit) {
                text.push(c);
                self.pos += 1;
                decimals += 1;
            }
            if decimals == 0 {
                return err("il manque des chiffres après la virgule", self.pos);
            }
            if matches!(self.peek(), Some(',') | Some('.')) {
                return err("un nombre ne peut avoir qu'une seule virgule", self.pos);
            }
        }
        text.parse::<f64>()
            .or_else(|_| err("nombre mal écrit", start))
    }
}

fn parse(text: &str) -> Result<(f64, Parser), ParseError> {
    let mut p = Parser::new(text);
    if p.chars.is_empty() {
        return err("la réponse est vide", 0);
    }
    let v = p.expr()?;
    if p.pos < p.chars.len() {
        let c = p.chars[p.pos];
        return err(format!("le caractère « {c} » n'a pas de sens ici"), p.pos);
    }
    if !v.is_finite() {
        return err("le résultat n'est pas un nombre fini", 0);
    }
    Ok((v, p))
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
    let (v, p) = parse(text)?;
    if p.saw_degree {
        return err("un nombre est attendu ici, pas un angle en degrés", 0);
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
    let trimmed = text.trim_end();
    let lower = trimmed.to_lowercase();
    let (body, explicit_rad) = if lower.ends_with("rad") {
        (&trimmed[..trimmed.len() - 3], true)
    } else {
        (trimmed, false)
    };
    let (v, p) = parse(body)?;
    if explicit_rad && p.saw_degree {
        return err(
            "un angle ne peut pas être à la fois en degrés et en radians",
            0,
        );
    }
    if p.saw_degree || p.saw_pi || explicit_rad || default_unit == AngleUnit::Radians {
        Ok(v)
    } else {
        Ok(v.to_radians())
    }
}
