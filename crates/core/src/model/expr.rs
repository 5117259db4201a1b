//! Small arithmetic expressions over a model's parameters, for geometry coefficients and road
//! positions: numbers, parameter names, unary minus, `+ - * /` and parentheses, e.g.
//! `-front.distance` or `1 / (left.distance + right.distance)`.
//!
//! An expression is bounded before and while it is parsed, so that no text can exhaust a stack:
//! evaluation, display and drop recurse over the tree, and an importer may run the FMU on a
//! thread of a few hundred kilobytes.

use std::ops::Range;

use crate::error::quoted;

/// The longest expression text, in bytes: a geometry coefficient needs a few dozen.
pub const MAX_LENGTH: usize = 1000;
/// The most operators (`+ - * /` and signs) in one expression, which bounds the tree's depth.
pub const MAX_OPERATORS: usize = 100;
/// The deepest nesting of parentheses.
pub const MAX_NESTING: usize = 16;

#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Number(f64),
    /// A parameter, by index into the model's parameter list.
    Parameter(usize),
    Negate(Box<Expr>),
    Binary(Op, Box<Expr>, Box<Expr>),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    Add,
    Subtract,
    Multiply,
    Divide,
}

/// Why a text is not an expression, and where (a byte range of the text).
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    pub span: Range<usize>,
    pub message: String,
}

impl Expr {
    pub fn value(&self, parameters: &[f64]) -> f64 {
        match self {
            Expr::Number(x) => *x,
            Expr::Parameter(i) => parameters[*i],
            Expr::Negate(e) => -e.value(parameters),
            Expr::Binary(op, a, b) => {
                let (a, b) = (a.value(parameters), b.value(parameters));
                match op {
                    Op::Add => a + b,
                    Op::Subtract => a - b,
                    Op::Multiply => a * b,
                    Op::Divide => a / b,
                }
            }
        }
    }

    /// The expression's dimension as exponents of kg, m and s (radians count as 1, as a lever
    /// arm in m turns an angle into a length), from its parameters' `dimension`s; `None` where
    /// it is a plain number, which takes any. An error says what it adds to what.
    pub fn dimension(&self, dimension: &dyn Fn(usize) -> [i32; 3]) -> Result<Option<[i32; 3]>, String> {
        let combined = |a: [i32; 3], b: [i32; 3], sign: i32| [a[0] + sign * b[0], a[1] + sign * b[1], a[2] + sign * b[2]];
        Ok(match self {
            Expr::Number(_) => None,
            Expr::Parameter(i) => Some(dimension(*i)),
            Expr::Negate(e) => e.dimension(dimension)?,
            Expr::Binary(op, a, b) => {
                let (a, b) = (a.dimension(dimension)?, b.dimension(dimension)?);
                match (op, a, b) {
                    (Op::Add | Op::Subtract, Some(x), Some(y)) if x != y => {
                        return Err(format!("adds {} to {}", dimension_name(x), dimension_name(y)));
                    }
                    (Op::Add | Op::Subtract, x, y) => x.or(y),
                    (Op::Multiply, x, y) => {
                        Some(combined(x.unwrap_or_default(), y.unwrap_or_default(), 1)).filter(|_| x.is_some() || y.is_some())
                    }
                    (Op::Divide, x, y) => {
                        Some(combined(x.unwrap_or_default(), y.unwrap_or_default(), -1)).filter(|_| x.is_some() || y.is_some())
                    }
                }
            }
        })
    }

    /// The parameters the expression reads.
    pub fn parameters(&self, into: &mut Vec<usize>) {
        match self {
            Expr::Number(_) => {}
            Expr::Parameter(i) => into.push(*i),
            Expr::Negate(e) => e.parameters(into),
            Expr::Binary(_, a, b) => {
                a.parameters(into);
                b.parameters(into);
            }
        }
    }

    /// Parses `text`, resolving each parameter name with `resolve` (`None`: unknown, and the
    /// error message is `unknown(name)`).
    pub fn parse(text: &str, resolve: &dyn Fn(&str) -> Option<usize>, unknown: &dyn Fn(&str) -> String) -> Result<Expr, ParseError> {
        if text.len() > MAX_LENGTH {
            let end = text.floor_char_boundary(MAX_LENGTH);
            return Err(ParseError {
                span: end..text.len(),
                message: format!("the expression is {} bytes long: expressions have at most {MAX_LENGTH}", text.len()),
            });
        }
        let mut parser = Parser { text, at: 0, resolve, unknown, operators: 0, nesting: 0 };
        let e = parser.sum()?;
        parser.skip_space();
        if parser.at < text.len() {
            let rest = &text[parser.at..];
            let message = match rest.chars().next() {
                Some(op @ ('^' | '%')) => {
                    format!("{op:?} is not an operator of the expressions: they have + - * / and parentheses (write x * x for a square)")
                }
                _ if rest.starts_with("**") => {
                    "\"**\" is not an operator of the expressions: they have + - * / and parentheses (write x * x for a square)".to_string()
                }
                _ => "unexpected text after the expression".to_string(),
            };
            return Err(parser.error(parser.at..text.len(), message));
        }
        Ok(e)
    }

    /// The expression as a person writes it, with parameter names from `names`.
    pub fn display(&self, names: &dyn Fn(usize) -> String) -> String {
        fn go(e: &Expr, names: &dyn Fn(usize) -> String, parent: u8) -> String {
            let (text, precedence) = match e {
                Expr::Number(x) => (format!("{x}"), 3),
                Expr::Parameter(i) => (names(*i), 3),
                Expr::Negate(inner) => (format!("-{}", go(inner, names, 3)), 2),
                Expr::Binary(op, a, b) => {
                    let (symbol, p) = match op {
                        Op::Add => ("+", 0),
                        Op::Subtract => ("-", 0),
                        Op::Multiply => ("*", 1),
                        Op::Divide => ("/", 1),
                    };
                    (format!("{} {symbol} {}", go(a, names, p), go(b, names, p + 1)), p)
                }
            };
            if precedence < parent { format!("({text})") } else { text }
        }
        go(self, names, 0)
    }
}

/// A dimension as a person writes it: `kg.m/s2`, `1/m`, `1` for none.
pub fn dimension_name(d: [i32; 3]) -> String {
    let part = |name: &str, e: i32| match e {
        1 => name.to_string(),
        e => format!("{name}{e}"),
    };
    let up: Vec<String> = ["kg", "m", "s"].iter().zip(d).filter(|(_, e)| *e > 0).map(|(n, e)| part(n, e)).collect();
    let down: Vec<String> = ["kg", "m", "s"].iter().zip(d).filter(|(_, e)| *e < 0).map(|(n, e)| part(n, -e)).collect();
    let up = if up.is_empty() { "1".to_string() } else { up.join(".") };
    if down.is_empty() { up } else { format!("{up}/{}", down.join(".")) }
}

struct Parser<'a> {
    text: &'a str,
    at: usize,
    resolve: &'a dyn Fn(&str) -> Option<usize>,
    unknown: &'a dyn Fn(&str) -> String,
    /// Operators read so far, against [`MAX_OPERATORS`].
    operators: usize,
    /// Parentheses open here, against [`MAX_NESTING`].
    nesting: usize,
}

impl Parser<'_> {
    /// Counts the operator just read at `at - 1`.
    fn operator(&mut self) -> Result<(), ParseError> {
        self.operators += 1;
        if self.operators > MAX_OPERATORS {
            return Err(
                self.error(self.at - 1..self.at, format!("more than {MAX_OPERATORS} operators: an expression has at most {MAX_OPERATORS}"))
            );
        }
        Ok(())
    }

    fn error(&self, span: Range<usize>, message: impl Into<String>) -> ParseError {
        ParseError { span, message: message.into() }
    }

    fn skip_space(&mut self) {
        while self.text[self.at..].starts_with([' ', '\t']) {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.text[self.at..].chars().next()
    }

    fn sum(&mut self) -> Result<Expr, ParseError> {
        let mut left = self.product()?;
        while let Some(c @ ('+' | '-')) = self.peek() {
            self.at += 1;
            self.operator()?;
            let op = if c == '+' { Op::Add } else { Op::Subtract };
            left = Expr::Binary(op, Box::new(left), Box::new(self.product()?));
        }
        Ok(left)
    }

    fn product(&mut self) -> Result<Expr, ParseError> {
        let mut left = self.unary()?;
        while let Some(c @ ('*' | '/')) = self.peek() {
            self.at += 1;
            self.operator()?;
            let op = if c == '*' { Op::Multiply } else { Op::Divide };
            left = Expr::Binary(op, Box::new(left), Box::new(self.unary()?));
        }
        Ok(left)
    }

    fn unary(&mut self) -> Result<Expr, ParseError> {
        match self.peek() {
            Some('-') => {
                self.at += 1;
                self.operator()?;
                Ok(Expr::Negate(Box::new(self.unary()?)))
            }
            Some('+') => {
                self.at += 1;
                self.operator()?;
                self.unary()
            }
            _ => self.atom(),
        }
    }

    fn atom(&mut self) -> Result<Expr, ParseError> {
        let start = self.at;
        match self.peek() {
            None => Err(self.error(start..start, "an expression is missing here")),
            Some('(') => {
                let open = self.at;
                self.at += 1;
                self.nesting += 1;
                if self.nesting > MAX_NESTING {
                    return Err(self
                        .error(open..open + 1, format!("parentheses nest more than {MAX_NESTING} deep: expressions allow {MAX_NESTING}")));
                }
                let inner = self.sum()?;
                self.nesting -= 1;
                if self.peek() != Some(')') {
                    return Err(self.error(open..open + 1, "this parenthesis is not closed"));
                }
                self.at += 1;
                Ok(inner)
            }
            Some(c) if c.is_ascii_digit() || c == '.' => {
                let start = self.at;
                let rest = &self.text[start..];
                let mut end = rest.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(rest.len());
                // An exponent: e or E, an optional sign, digits.
                if rest[end..].starts_with(['e', 'E']) {
                    let after = &rest[end + 1..];
                    let sign = after.starts_with(['+', '-']) as usize;
                    let digits = after[sign..].find(|c: char| !c.is_ascii_digit()).unwrap_or(after.len() - sign);
                    if digits > 0 {
                        end += 1 + sign + digits;
                    }
                }
                let span = start..start + end;
                self.at = span.end;
                match self.text[span.clone()].parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(Expr::Number(x)),
                    _ => Err(self.error(span.clone(), format!("{} is not a number", quoted(&self.text[span])))),
                }
            }
            Some(c) if c.is_ascii_alphabetic() || c == '_' => {
                let start = self.at;
                let rest = &self.text[start..];
                let mut end = rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '.')).unwrap_or(rest.len());
                // An index, as a table's forces have: `name[3]`.
                if let Some(index) = rest[end..].strip_prefix('[') {
                    let digits = index.find(|c: char| !c.is_ascii_digit()).unwrap_or(index.len());
                    if digits > 0 && index[digits..].starts_with(']') {
                        end += digits + 2;
                    }
                }
                let span = start..start + end;
                self.at = span.end;
                let name = &self.text[span.clone()];
                (self.resolve)(name).map(Expr::Parameter).ok_or_else(|| self.error(span, (self.unknown)(name)))
            }
            Some(c) => {
                Err(self.error(start..start + c.len_utf8(), format!("unexpected {c:?}: expected a number, a parameter name, '-' or '('")))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NAMES: [&str; 3] = ["left.distance", "right.distance", "front.distance"];

    fn parse(text: &str) -> Result<Expr, ParseError> {
        Expr::parse(text, &|n| NAMES.iter().position(|k| *k == n), &|n| format!("unknown parameter {n}"))
    }

    #[test]
    fn evaluates_with_precedence_and_parentheses() {
        let p = [0.7, 0.75, 1.4];
        let cases = [
            ("-front.distance", -1.4),
            ("1 / (left.distance + right.distance)", 1.0 / 1.45),
            ("-1/(left.distance+right.distance)", -1.0 / 1.45),
            ("2 * left.distance - right.distance / 3", 1.4 - 0.25),
            ("1.5e-1 + 2E2 - 3", 0.15 + 200.0 - 3.0),
            ("--front.distance", 1.4),
            ("10 - 4 - 3", 3.0),
            ("12 / 3 / 2", 2.0),
        ];
        for (text, expected) in cases {
            let value = parse(text).unwrap().value(&p);
            assert!((value - expected).abs() <= 1e-15 * expected.abs(), "{text}: {value} vs {expected}");
        }
    }

    #[test]
    fn display_reparses_to_the_same_value() {
        let p = [0.7, 0.75, 1.4];
        for text in ["1 / (left.distance + right.distance)", "-(front.distance - 2) * 3", "10 - (4 - 3)", "2 / (3 * left.distance)"] {
            let e = parse(text).unwrap();
            let shown = e.display(&|i| NAMES[i].to_string());
            assert_eq!(parse(&shown).unwrap().value(&p), e.value(&p), "{text} shown as {shown}");
        }
    }

    #[test]
    fn errors_point_at_the_problem() {
        let cases = [
            ("front.distance + rear.distance", 17..30, "unknown parameter rear.distance"),
            ("(1 + 2", 0..1, "not closed"),
            ("1 +", 3..3, "missing"),
            ("2 $ 3", 2..5, "after the expression"),
            ("* 3", 0..1, "unexpected '*'"),
            ("1.2.3", 0..5, "not a number"),
            ("", 0..0, "missing"),
        ];
        for (text, span, message) in cases {
            let e = parse(text).unwrap_err();
            assert_eq!(e.span, span, "{text}: {e:?}");
            assert!(e.message.contains(message), "{text}: {e:?}");
        }
    }

    #[test]
    fn limits_are_refused_at_the_first_place_beyond_them() {
        let at_limits = format!("{}{}1{}", "(".repeat(MAX_NESTING), "-".repeat(MAX_OPERATORS - 1), ")".repeat(MAX_NESTING));
        assert_eq!(parse(&at_limits).unwrap().value(&[]), -1.0);
        let cases = [
            (format!("{}1{}", "(".repeat(17), ")".repeat(17)), 16..17, "nest more than 16"),
            ("-".repeat(101) + "1", 100..101, "more than 100 operators"),
            ("1+".repeat(100) + "1*2", 201..202, "more than 100 operators"),
            ("1".repeat(1001), 1000..1001, "1001 bytes long"),
        ];
        for (text, span, message) in cases {
            let e = parse(&text).unwrap_err();
            assert_eq!(e.span, span, "{e:?}");
            assert!(e.message.contains(message), "{e:?}");
        }
    }

    #[test]
    fn dimensions_follow_the_parameters_and_numbers_take_any() {
        // left.distance and right.distance in m, front.distance in N/m.
        let dimension = |i: usize| if i < 2 { [0, 1, 0] } else { [1, 0, -2] };
        let of = |text: &str| parse(text).unwrap().dimension(&dimension);
        assert_eq!(of("2"), Ok(None));
        assert_eq!(of("-left.distance"), Ok(Some([0, 1, 0])));
        assert_eq!(of("1 / (left.distance + right.distance)"), Ok(Some([0, -1, 0])));
        assert_eq!(of("left.distance - 0.1"), Ok(Some([0, 1, 0])));
        assert_eq!(of("left.distance / right.distance"), Ok(Some([0, 0, 0])));
        assert_eq!(of("left.distance + front.distance"), Err("adds m to kg/s2".to_string()));
        assert_eq!(dimension_name([1, 1, -2]), "kg.m/s2");
        assert_eq!(dimension_name([0, -1, 0]), "1/m");
    }
}
