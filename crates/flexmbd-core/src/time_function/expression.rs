//! Time functions written as expressions in t [s], e.g. `"6*t - 45"`, `"0.01*sin(2*pi*5*t)"`,
//! `"if(t < 0.2, 375*t^2, 150*t - 15)"`: parsed once into a tree, evaluated with f, f′ and f″
//! exact (forward-mode differentiation on second-order dual numbers), never by a general-purpose
//! evaluator. No maintained crate differentiates twice through `min`, `max` and `if`, which
//! piecewise drives need.
//!
//! Grammar: numbers, `t`, `pi`, `+ - * / ^` (`^` binds tightest and to the right; unary minus
//! below it, so `-t^2` is −(t²)), parentheses, `sin cos tan exp log sqrt abs` of one argument,
//! `min max` of two, and `if(a < b, then, else)` with `<`, `<=`, `>`, `>=`.

use std::fmt;

/// (f, f′, f″) at one time: the value and its first two derivatives with respect to t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jet {
    /// f(t).
    pub value: f64,
    /// f′(t).
    pub first: f64,
    /// f″(t).
    pub second: f64,
}

impl Jet {
    fn constant(value: f64) -> Jet {
        Jet {
            value,
            first: 0.0,
            second: 0.0,
        }
    }

    /// g(f) by the chain rule: (g, g′ f′, g″ f′² + g′ f″), given g, g′, g″ at f.
    fn chain(self, g: f64, g1: f64, g2: f64) -> Jet {
        Jet {
            value: g,
            first: g1 * self.first,
            second: g2 * self.first * self.first + g1 * self.second,
        }
    }

    fn add(self, b: Jet) -> Jet {
        Jet {
            value: self.value + b.value,
            first: self.first + b.first,
            second: self.second + b.second,
        }
    }

    fn neg(self) -> Jet {
        Jet {
            value: -self.value,
            first: -self.first,
            second: -self.second,
        }
    }

    fn mul(self, b: Jet) -> Jet {
        Jet {
            value: self.value * b.value,
            first: self.first * b.value + self.value * b.first,
            second: self.second * b.value + 2.0 * self.first * b.first + self.value * b.second,
        }
    }

    fn div(self, b: Jet) -> Jet {
        let q = self.value / b.value;
        let q1 = (self.first - q * b.first) / b.value;
        Jet {
            value: q,
            first: q1,
            second: (self.second - 2.0 * q1 * b.first - q * b.second) / b.value,
        }
    }

    fn pow(self, b: Jet) -> Jet {
        if b.first == 0.0 && b.second == 0.0 {
            let (x, p) = (self.value, b.value);
            self.chain(x.powf(p), p * x.powf(p - 1.0), p * (p - 1.0) * x.powf(p - 2.0))
        } else {
            // a^b = exp(b ln a)
            let ln = self.chain(self.value.ln(), 1.0 / self.value, -1.0 / (self.value * self.value));
            let e = b.mul(ln);
            let v = e.value.exp();
            e.chain(v, v, v)
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Function {
    Sin,
    Cos,
    Tan,
    Exp,
    Log,
    Sqrt,
    Abs,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Comparison {
    Less,
    LessEqual,
    Greater,
    GreaterEqual,
}

/// The parsed tree.
#[derive(Clone, Debug, PartialEq)]
enum Node {
    Number(f64),
    Time,
    Neg(Box<Node>),
    Binary(char, Box<Node>, Box<Node>),
    Call(Function, Box<Node>),
    Min(Box<Node>, Box<Node>),
    Max(Box<Node>, Box<Node>),
    If(Comparison, Box<Node>, Box<Node>, Box<Node>, Box<Node>),
}

impl Node {
    fn jet(&self, t: f64) -> Jet {
        match self {
            Node::Number(x) => Jet::constant(*x),
            Node::Time => Jet {
                value: t,
                first: 1.0,
                second: 0.0,
            },
            Node::Neg(a) => a.jet(t).neg(),
            Node::Binary(op, a, b) => {
                let (a, b) = (a.jet(t), b.jet(t));
                match op {
                    '+' => a.add(b),
                    '-' => a.add(b.neg()),
                    '*' => a.mul(b),
                    '/' => a.div(b),
                    _ => a.pow(b),
                }
            }
            Node::Call(f, a) => {
                let a = a.jet(t);
                let x = a.value;
                match f {
                    Function::Sin => a.chain(x.sin(), x.cos(), -x.sin()),
                    Function::Cos => a.chain(x.cos(), -x.sin(), -x.cos()),
                    Function::Tan => {
                        let (tan, sec2) = (x.tan(), 1.0 + x.tan() * x.tan());
                        a.chain(tan, sec2, 2.0 * tan * sec2)
                    }
                    Function::Exp => a.chain(x.exp(), x.exp(), x.exp()),
                    Function::Log => a.chain(x.ln(), 1.0 / x, -1.0 / (x * x)),
                    Function::Sqrt => a.chain(x.sqrt(), 0.5 / x.sqrt(), -0.25 / (x * x.sqrt())),
                    Function::Abs => a.chain(x.abs(), if x < 0.0 { -1.0 } else { 1.0 }, 0.0),
                }
            }
            Node::Min(a, b) | Node::Max(a, b) => {
                let (a, b) = (a.jet(t), b.jet(t));
                let first = matches!(self, Node::Min(..)) == (a.value <= b.value);
                if first {
                    a
                } else {
                    b
                }
            }
            Node::If(cmp, a, b, then, otherwise) => {
                let (a, b) = (a.jet(t).value, b.jet(t).value);
                let holds = match cmp {
                    Comparison::Less => a < b,
                    Comparison::LessEqual => a <= b,
                    Comparison::Greater => a > b,
                    Comparison::GreaterEqual => a >= b,
                };
                if holds {
                    then.jet(t)
                } else {
                    otherwise.jet(t)
                }
            }
        }
    }
}

/// A parsed expression in t.
#[derive(Clone, Debug, PartialEq)]
pub struct Expression(Node);

/// Why an expression cannot be read: the message and the character position (from 0).
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    /// What is wrong.
    pub message: String,
    /// Where, as a character index into the text.
    pub position: usize,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} at character {}", self.message, self.position + 1)
    }
}

impl Expression {
    /// Parses `text`; the error says what was expected where.
    pub fn parse(text: &str) -> Result<Expression, ParseError> {
        let mut p = Parser {
            chars: text.chars().collect(),
            at: 0,
        };
        let node = p.sum()?;
        p.skip_space();
        if p.at < p.chars.len() {
            return Err(p.error(format!("unexpected '{}'", p.chars[p.at])));
        }
        Ok(Expression(node))
    }

    /// (f, f′, f″) at t [s].
    pub fn evaluate(&self, t: f64) -> Jet {
        self.0.jet(t)
    }
}

struct Parser {
    chars: Vec<char>,
    at: usize,
}

impl Parser {
    fn error(&self, message: String) -> ParseError {
        ParseError {
            message,
            position: self.at,
        }
    }

    fn skip_space(&mut self) {
        while self.chars.get(self.at).is_some_and(|c| c.is_whitespace()) {
            self.at += 1;
        }
    }

    fn peek(&mut self) -> Option<char> {
        self.skip_space();
        self.chars.get(self.at).copied()
    }

    fn expect(&mut self, c: char) -> Result<(), ParseError> {
        if self.peek() == Some(c) {
            self.at += 1;
            Ok(())
        } else {
            Err(self.error(format!("expected '{c}'")))
        }
    }

    /// operand (op operand)*, left to right, for the operators `ops` of one precedence.
    fn left_to_right(
        &mut self,
        ops: [char; 2],
        operand: fn(&mut Parser) -> Result<Node, ParseError>,
    ) -> Result<Node, ParseError> {
        let mut node = operand(self)?;
        while let Some(op) = self.peek().filter(|c| ops.contains(c)) {
            self.at += 1;
            node = Node::Binary(op, Box::new(node), Box::new(operand(self)?));
        }
        Ok(node)
    }

    fn sum(&mut self) -> Result<Node, ParseError> {
        self.left_to_right(['+', '-'], Parser::product)
    }

    fn product(&mut self) -> Result<Node, ParseError> {
        self.left_to_right(['*', '/'], Parser::unary)
    }

    fn unary(&mut self) -> Result<Node, ParseError> {
        match self.peek() {
            Some('-') => {
                self.at += 1;
                Ok(Node::Neg(Box::new(self.unary()?)))
            }
            Some('+') => {
                self.at += 1;
                self.unary()
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Node, ParseError> {
        let base = self.atom()?;
        if self.peek() == Some('^') {
            self.at += 1;
            return Ok(Node::Binary('^', Box::new(base), Box::new(self.unary()?)));
        }
        Ok(base)
    }

    fn atom(&mut self) -> Result<Node, ParseError> {
        match self.peek() {
            Some('(') => {
                self.at += 1;
                let node = self.sum()?;
                self.expect(')')?;
                Ok(node)
            }
            Some(c) if c.is_ascii_digit() || c == '.' => self.number(),
            Some(c) if c.is_ascii_alphabetic() => self.name(),
            Some(c) => Err(self.error(format!("unexpected '{c}'"))),
            None => Err(self.error("the expression ends too early".into())),
        }
    }

    fn number(&mut self) -> Result<Node, ParseError> {
        let start = self.at;
        let digits = |p: &mut Parser| {
            while p.chars.get(p.at).is_some_and(|c| c.is_ascii_digit()) {
                p.at += 1;
            }
        };
        digits(self);
        if self.chars.get(self.at) == Some(&'.') {
            self.at += 1;
            digits(self);
        }
        if matches!(self.chars.get(self.at), Some('e' | 'E'))
            && self
                .chars
                .get(self.at + 1)
                .is_some_and(|c| c.is_ascii_digit() || *c == '-' || *c == '+')
        {
            self.at += 2;
            digits(self);
        }
        let text: String = self.chars[start..self.at].iter().collect();
        text.parse().map(Node::Number).map_err(|_| ParseError {
            message: format!("'{text}' is not a number"),
            position: start,
        })
    }

    fn name(&mut self) -> Result<Node, ParseError> {
        let start = self.at;
        while self
            .chars
            .get(self.at)
            .is_some_and(|c| c.is_ascii_alphanumeric() || *c == '_')
        {
            self.at += 1;
        }
        let name: String = self.chars[start..self.at].iter().collect();
        let unknown = || ParseError {
            message: format!("unknown name '{name}': use t, pi, sin, cos, tan, exp, log, sqrt, abs, min, max or if"),
            position: start,
        };
        let function = match name.as_str() {
            "t" => return Ok(Node::Time),
            "pi" => return Ok(Node::Number(std::f64::consts::PI)),
            "sin" => Function::Sin,
            "cos" => Function::Cos,
            "tan" => Function::Tan,
            "exp" => Function::Exp,
            "log" => Function::Log,
            "sqrt" => Function::Sqrt,
            "abs" => Function::Abs,
            "min" | "max" => {
                self.expect('(')?;
                let a = self.sum()?;
                self.expect(',')?;
                let b = self.sum()?;
                self.expect(')')?;
                let (a, b) = (Box::new(a), Box::new(b));
                return Ok(if name == "min" {
                    Node::Min(a, b)
                } else {
                    Node::Max(a, b)
                });
            }
            "if" => return self.condition(),
            _ => return Err(unknown()),
        };
        self.expect('(')?;
        let argument = self.sum()?;
        self.expect(')')?;
        Ok(Node::Call(function, Box::new(argument)))
    }

    /// `if(a < b, then, else)`, after the name.
    fn condition(&mut self) -> Result<Node, ParseError> {
        self.expect('(')?;
        let a = self.sum()?;
        let cmp = match self.peek() {
            Some('<') => Comparison::Less,
            Some('>') => Comparison::Greater,
            _ => return Err(self.error("expected a comparison <, <=, > or >=".into())),
        };
        self.at += 1;
        let cmp = if self.chars.get(self.at) == Some(&'=') {
            self.at += 1;
            match cmp {
                Comparison::Less => Comparison::LessEqual,
                _ => Comparison::GreaterEqual,
            }
        } else {
            cmp
        };
        let b = self.sum()?;
        self.expect(',')?;
        let then = self.sum()?;
        self.expect(',')?;
        let otherwise = self.sum()?;
        self.expect(')')?;
        Ok(Node::If(
            cmp,
            Box::new(a),
            Box::new(b),
            Box::new(then),
            Box::new(otherwise),
        ))
    }
}

#[cfg(test)]
mod tests;
