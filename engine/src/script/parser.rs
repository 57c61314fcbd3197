//! Recursive-descent parser with BT.CPP's operator precedence (lowest first): assignment,
//! `?:`, `|| &&` (one level, left to right), comparison chains, `..`, `+ -`, `* /`,
//! `| ^`, `&`, prefix `- ! ~`.

use super::ast::{AssignOp, BinOp, CmpOp, Expr, Script, UnOp};
use super::lexer::{Tok, Token, tokenize};
use super::parse_error::ParseError;
use crate::value::Value;

/// The longest script (bytes) a port or attribute may hold.
pub const MAX_SCRIPT_BYTES: usize = 65_536;

/// Parse a script.
pub fn parse(source: &str) -> Result<Script, ParseError> {
    if source.len() > MAX_SCRIPT_BYTES {
        return Err(ParseError::new(
            0,
            format!(
                "a script of {} bytes is longer than {MAX_SCRIPT_BYTES}",
                source.len()
            ),
        ));
    }
    let tokens = tokenize(source)?;
    let mut p = Parser {
        tokens,
        pos: 0,
        depth: 0,
    };
    let mut exprs = Vec::new();
    if p.peek() != &Tok::End {
        loop {
            exprs.push(p.assignment()?);
            match p.peek() {
                Tok::End => break,
                Tok::Semi => {
                    p.pos += 1;
                    if p.peek() == &Tok::End {
                        // BT.CPP's grammar has separators, not terminators.
                        return Err(p.error("expected an expression after ';'"));
                    }
                }
                _ => return Err(p.error("expected ';' or the end of the script")),
            }
        }
    }
    if exprs.is_empty() {
        return Err(ParseError::new(0, "empty script"));
    }
    Ok(Script {
        source: source.to_string(),
        exprs,
    })
}

struct Parser {
    tokens: Vec<Token>,
    pos: usize,
    depth: usize,
}

/// Deeper nesting than this is refused rather than risking the stack: brackets, prefix
/// operators and chained binary operators all count (a chain of `n` operators counts `n`, so
/// the left-deep tree of `1 + 1 + …` that the evaluator recurses through stays this shallow).
pub const MAX_DEPTH: usize = 128;

impl Parser {
    /// One level deeper; refused past [`MAX_DEPTH`].
    fn deeper(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ParseError::new(
                self.col(),
                format!(
                    "expression nested deeper than {MAX_DEPTH} levels (brackets, prefix and chained operators count)"
                ),
            ));
        }
        Ok(())
    }

    fn peek(&self) -> &Tok {
        &self.tokens[self.pos].tok
    }

    fn col(&self) -> usize {
        self.tokens[self.pos].col
    }

    fn error(&self, msg: &str) -> ParseError {
        let found = match self.peek() {
            Tok::End => "the end of the script".to_string(),
            Tok::Op(o) => format!("'{o}'"),
            Tok::Semi => "';'".to_string(),
            Tok::Ident(n) => format!("'{n}'"),
            Tok::Int(i) => i.to_string(),
            Tok::Real(r) => r.to_string(),
            Tok::Str(s) => format!("'{s}'"),
            Tok::True => "true".to_string(),
            Tok::False => "false".to_string(),
        };
        ParseError::new(self.col(), format!("{msg}, found {found}"))
    }

    fn eat_op(&mut self, op: &str) -> bool {
        if matches!(self.peek(), Tok::Op(o) if *o == op) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn assignment(&mut self) -> Result<Expr, ParseError> {
        self.deeper()?;
        let result = self.assignment_inner();
        self.depth -= 1;
        result
    }

    fn assignment_inner(&mut self) -> Result<Expr, ParseError> {
        let start = self.col();
        let lhs = self.conditional()?;
        let op = match self.peek() {
            Tok::Op(":=") => AssignOp::Create,
            Tok::Op("=") => AssignOp::Existing,
            Tok::Op("+=") => AssignOp::Plus,
            Tok::Op("-=") => AssignOp::Minus,
            Tok::Op("*=") => AssignOp::Times,
            Tok::Op("/=") => AssignOp::Div,
            _ => return Ok(lhs),
        };
        let Expr::Name(name) = lhs else {
            return Err(ParseError::new(
                start,
                "the left operand of an assignment must be a blackboard entry",
            ));
        };
        self.pos += 1;
        let rhs = self.conditional()?;
        if matches!(self.peek(), Tok::Op(":=" | "=" | "+=" | "-=" | "*=" | "/=")) {
            return Err(self.error("chained assignments are not allowed"));
        }
        Ok(Expr::Assign(op, name, Box::new(rhs)))
    }

    fn conditional(&mut self) -> Result<Expr, ParseError> {
        let cond = self.logical()?;
        if !self.eat_op("?") {
            return Ok(cond);
        }
        let then = self.assignment()?;
        if !self.eat_op(":") {
            return Err(self.error("expected ':' in a conditional expression"));
        }
        let otherwise = self.logical()?;
        if matches!(self.peek(), Tok::Op("?")) {
            return Err(self.error("nested conditionals need parentheses"));
        }
        Ok(Expr::If(
            Box::new(cond),
            Box::new(then),
            Box::new(otherwise),
        ))
    }

    fn logical(&mut self) -> Result<Expr, ParseError> {
        let base = self.depth;
        let mut lhs = self.comparison()?;
        loop {
            let op = match self.peek() {
                Tok::Op("||") => BinOp::Or,
                Tok::Op("&&") => BinOp::And,
                _ => {
                    self.depth = base;
                    return Ok(lhs);
                }
            };
            self.pos += 1;
            self.deeper()?;
            let rhs = self.comparison()?;
            lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs));
        }
    }

    fn comparison(&mut self) -> Result<Expr, ParseError> {
        let first = self.concat()?;
        let mut ops = Vec::new();
        let mut operands = vec![first];
        loop {
            let op = match self.peek() {
                Tok::Op("==") => CmpOp::Eq,
                Tok::Op("!=") => CmpOp::Ne,
                Tok::Op("<") => CmpOp::Lt,
                Tok::Op(">") => CmpOp::Gt,
                Tok::Op("<=") => CmpOp::Le,
                Tok::Op(">=") => CmpOp::Ge,
                _ => break,
            };
            self.pos += 1;
            ops.push(op);
            operands.push(self.concat()?);
        }
        if ops.is_empty() {
            Ok(operands.pop().expect("one operand"))
        } else {
            Ok(Expr::Compare(ops, operands))
        }
    }

    fn left_assoc(
        &mut self,
        ops: &[(&str, BinOp)],
        next: fn(&mut Parser) -> Result<Expr, ParseError>,
    ) -> Result<Expr, ParseError> {
        let base = self.depth;
        let mut lhs = next(self)?;
        loop {
            let Some(op) = ops
                .iter()
                .find(|(s, _)| matches!(self.peek(), Tok::Op(o) if o == s))
                .map(|(_, op)| *op)
            else {
                self.depth = base;
                return Ok(lhs);
            };
            self.pos += 1;
            self.deeper()?;
            let rhs = next(self)?;
            lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs));
        }
    }

    /// BT.CPP's grammar puts arithmetic, bitwise operators and `..` in separate groups: an
    /// expression uses one of them, mixing needs parentheses (`(1 + 1) .. 'x'`).
    fn concat(&mut self) -> Result<Expr, ParseError> {
        let start = self.pos;
        let first = self.sum()?;
        // `(1 + 1) .. 'x'` is fine: the arithmetic is inside parentheses that span it all.
        let parenthesized = self.spans_parens(start);
        let is_math = |e: &Expr| {
            !parenthesized
                && matches!(
                    e,
                    Expr::Binary(BinOp::Plus | BinOp::Minus | BinOp::Times | BinOp::Div, _, _)
                )
        };
        let op = match self.peek() {
            Tok::Op("..") => BinOp::Concat,
            Tok::Op("&") | Tok::Op("|") | Tok::Op("^") => {
                if is_math(&first) {
                    return Err(
                        self.error("mixing arithmetic and bitwise operators needs parentheses")
                    );
                }
                let base = self.depth;
                let mut lhs = first;
                loop {
                    let op = match self.peek() {
                        Tok::Op("|") => BinOp::BitOr,
                        Tok::Op("^") => BinOp::BitXor,
                        _ => {
                            self.depth = base;
                            return Ok(lhs);
                        }
                    };
                    self.pos += 1;
                    self.deeper()?;
                    let rhs = self.bit_and()?;
                    lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs));
                }
            }
            _ => return Ok(first),
        };
        if is_math(&first) {
            return Err(self.error("mixing arithmetic and '..' needs parentheses"));
        }
        let base = self.depth;
        let mut lhs = first;
        while self.eat_op("..") {
            self.deeper()?;
            let rhs = self.sum()?;
            lhs = Expr::Binary(op, Box::new(lhs), Box::new(rhs));
        }
        self.depth = base;
        Ok(lhs)
    }

    /// Whether tokens `start..self.pos` are one parenthesized group.
    fn spans_parens(&self, start: usize) -> bool {
        if self.pos < start + 2 || self.tokens[start].tok != Tok::Op("(") {
            return false;
        }
        let mut depth = 0i32;
        for (i, t) in self.tokens[start..self.pos].iter().enumerate() {
            match t.tok {
                Tok::Op("(") => depth += 1,
                Tok::Op(")") => {
                    depth -= 1;
                    if depth == 0 {
                        return start + i == self.pos - 1;
                    }
                }
                _ => {}
            }
        }
        false
    }

    fn sum(&mut self) -> Result<Expr, ParseError> {
        self.left_assoc(&[("+", BinOp::Plus), ("-", BinOp::Minus)], Parser::product)
    }

    fn product(&mut self) -> Result<Expr, ParseError> {
        self.left_assoc(&[("*", BinOp::Times), ("/", BinOp::Div)], Parser::bit_and)
    }

    fn bit_and(&mut self) -> Result<Expr, ParseError> {
        self.left_assoc(&[("&", BinOp::BitAnd)], Parser::unary)
    }

    fn unary(&mut self) -> Result<Expr, ParseError> {
        if matches!(self.peek(), Tok::Op("+"))
            && matches!(self.tokens[self.pos + 1].tok, Tok::Int(_) | Tok::Real(_))
        {
            self.pos += 1;
            return self.atom();
        }
        let op = match self.peek() {
            Tok::Op("-") => UnOp::Negate,
            Tok::Op("!") => UnOp::Not,
            Tok::Op("~") => UnOp::Complement,
            _ => return self.atom(),
        };
        self.pos += 1;
        self.deeper()?;
        let operand = self.unary();
        self.depth -= 1;
        Ok(Expr::Unary(op, Box::new(operand?)))
    }

    fn atom(&mut self) -> Result<Expr, ParseError> {
        let tok = self.peek().clone();
        let e = match tok {
            Tok::Int(i) => Expr::Literal(Value::Int(i)),
            Tok::Real(r) => Expr::Literal(Value::Double(r)),
            Tok::Str(s) => Expr::Literal(Value::str(&s)),
            // BT.CPP's boolean literals are the integers 1 and 0.
            Tok::True => Expr::Literal(Value::Int(1)),
            Tok::False => Expr::Literal(Value::Int(0)),
            Tok::Ident(n) => Expr::Name(n),
            Tok::Op("(") => {
                self.pos += 1;
                let inner = self.assignment()?;
                if !self.eat_op(")") {
                    return Err(self.error("expected ')'"));
                }
                return Ok(inner);
            }
            _ => return Err(self.error("expected an operand")),
        };
        self.pos += 1;
        Ok(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(s: &str) -> ParseError {
        parse(s).expect_err(s)
    }

    #[test]
    fn parses_the_whole_language() {
        for s in [
            "a := 1",
            "a = b + 2 * 3",
            "a += 1; b -= 2; c *= 3; d /= 4",
            "msg := 'n=' .. n",
            "ok := a > 1 && b <= 2 || !c",
            "x := flag ? 1 : 2",
            "a < b <= c",
            "x := 0x1F & 3 | 4 ^ ~5",
            "s := \"double\"",
            "v := -1.5e3",
            "@root_key := true",
            "(a)",
        ] {
            parse(s).unwrap_or_else(|e| panic!("{s}: {e}"));
        }
    }

    #[test]
    fn reports_syntax_errors_with_columns() {
        assert_eq!(err("a := ").col, 5);
        assert_eq!(err("a := 1 +").col, 8);
        assert_eq!(err("1 := 2").col, 0);
        assert!(err("a := 'open").message.contains("unterminated"));
        assert!(err("").message.contains("empty"));
        assert!(err("a := 1b").message.contains("invalid suffix"));
        assert!(err("a := (1").message.contains("expected ')'"));
        assert!(err("a b").message.contains("expected ';'"));
        assert!(err("a := b := 1").message.contains("chained"));
        assert!(err("a # b").message.contains("unexpected character"));
        assert!(err("a := 1;").message.contains("after ';'"));
        assert!(err("x := 1 + 1 .. 'x'").message.contains("parentheses"));
        assert!(err("trueish := 1").message.contains("true"));
        parse("x := (1 + 1) .. 'x'").unwrap();
        parse("x := +3").unwrap();
    }
}
