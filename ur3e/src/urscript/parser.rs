//! URScript syntax tree and a recursive-descent parser for the subset hoist uses:
//! `def`/`end` functions (nested), `global`/`local`, assignment (also to list elements and
//! `+=`/`-=`), `if`/`elif`/`else`, `while`, `return`, `halt`, `break`, `continue`, calls with
//! positional and keyword arguments, lists, poses, arithmetic, comparisons, `and`/`or`/`not`.
//! Anything else (threads, `sec`, `thread`/`run`/`kill`, structs) is a syntax error naming the
//! line, as the real controller's compiler would report.

use crate::urscript::ScriptError;
use crate::urscript::lexer::{Spanned, Token, lex};

#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Int(i64),
    Float(f64),
    Bool(bool),
    Str(String),
    Var(String),
    List(Vec<Expr>),
    Pose(Vec<Expr>),
    Index(Box<Expr>, Box<Expr>),
    Unary(&'static str, Box<Expr>),
    Binary(&'static str, Box<Expr>, Box<Expr>),
    Call {
        name: String,
        args: Vec<Expr>,
        kwargs: Vec<(String, Expr)>,
        line: usize,
    },
}

#[derive(Clone, Debug, PartialEq)]
pub enum Stmt {
    Assign {
        name: String,
        index: Option<Expr>,
        value: Expr,
        scope: Scope,
        line: usize,
    },
    Expr(Expr),
    If {
        branches: Vec<(Expr, Vec<Stmt>)>,
        otherwise: Vec<Stmt>,
    },
    While {
        cond: Expr,
        body: Vec<Stmt>,
    },
    Def(Function),
    Return(Option<Expr>),
    Halt,
    Break,
    Continue,
}

/// Where an assignment puts its variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    /// Plain `x = ...`: the innermost existing variable, else a new local.
    Auto,
    Global,
    Local,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Function {
    pub name: String,
    pub params: Vec<(String, Option<Expr>)>,
    pub body: Vec<Stmt>,
}

/// A parsed program: top-level statements (usually one `def` and its call).
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    pub body: Vec<Stmt>,
}

struct Parser {
    toks: Vec<Spanned>,
    at: usize,
    /// Blocks, brackets and operators open at this point: bounds the syntax tree's depth (and
    /// so the interpreter's recursion) by [`MAX_NESTING`].
    nesting: usize,
}

/// The deepest a program may nest blocks, brackets and chained operators (a chain of `n`
/// operators counts `n`): the parser and the interpreter recurse once per level, and a program
/// from a client must not overflow their stacks. hoist's own programs nest at most 8.
pub const MAX_NESTING: usize = 64;

pub fn parse(src: &str) -> Result<Program, ScriptError> {
    let mut p = Parser {
        toks: lex(src)?,
        at: 0,
        nesting: 0,
    };
    let body = p.block(&[])?;
    if let Some(t) = p.toks.get(p.at) {
        return Err(ScriptError::Syntax {
            line: t.line,
            reason: format!("unexpected {:?}", t.token),
        });
    }
    Ok(Program { body })
}

impl Parser {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.at).map(|t| &t.token)
    }

    fn line(&self) -> usize {
        self.toks
            .get(self.at)
            .or(self.toks.last())
            .map_or(0, |t| t.line)
    }

    fn err<T>(&self, reason: impl Into<String>) -> Result<T, ScriptError> {
        Err(ScriptError::Syntax {
            line: self.line(),
            reason: reason.into(),
        })
    }

    fn next(&mut self) -> Option<Token> {
        let t = self.toks.get(self.at).map(|t| t.token.clone());
        self.at += 1;
        t
    }

    fn is_sym(&self, s: &str) -> bool {
        matches!(self.peek(), Some(Token::Sym(x)) if *x == s)
    }

    fn is_word(&self, w: &str) -> bool {
        matches!(self.peek(), Some(Token::Ident(x)) if x == w)
    }

    fn expect_sym(&mut self, s: &str) -> Result<(), ScriptError> {
        if self.is_sym(s) {
            self.at += 1;
            Ok(())
        } else {
            self.err(format!("expected '{s}', found {:?}", self.peek()))
        }
    }

    fn expect_newline(&mut self) -> Result<(), ScriptError> {
        match self.peek() {
            Some(Token::Newline) => {
                self.at += 1;
                Ok(())
            }
            None => Ok(()),
            other => self.err(format!("expected end of line, found {other:?}")),
        }
    }

    /// One level deeper; refused past [`MAX_NESTING`].
    fn deeper(&mut self) -> Result<(), ScriptError> {
        self.nesting += 1;
        if self.nesting > MAX_NESTING {
            return self.err(format!(
                "nested deeper than {MAX_NESTING} levels (blocks, brackets and chained operators)"
            ));
        }
        Ok(())
    }

    /// `f` one level deeper.
    fn nested<T>(
        &mut self,
        f: impl FnOnce(&mut Self) -> Result<T, ScriptError>,
    ) -> Result<T, ScriptError> {
        self.deeper()?;
        let r = f(self);
        self.nesting -= 1;
        r
    }

    fn ident(&mut self) -> Result<String, ScriptError> {
        match self.next() {
            Some(Token::Ident(s)) => Ok(s),
            other => {
                self.at -= 1;
                self.err(format!("expected a name, found {other:?}"))
            }
        }
    }

    /// Statements until one of `stops` (a keyword, not consumed) or the end of input.
    fn block(&mut self, stops: &[&str]) -> Result<Vec<Stmt>, ScriptError> {
        self.nested(|p| p.block_items(stops))
    }

    fn block_items(&mut self, stops: &[&str]) -> Result<Vec<Stmt>, ScriptError> {
        let mut out = Vec::new();
        loop {
            match self.peek() {
                None => {
                    if stops.is_empty() {
                        return Ok(out);
                    }
                    return self.err(format!("missing '{}'", stops[0]));
                }
                Some(Token::Newline) => {
                    self.at += 1;
                }
                Some(Token::Ident(w)) if stops.contains(&w.as_str()) => return Ok(out),
                _ => out.push(self.statement()?),
            }
        }
    }

    fn statement(&mut self) -> Result<Stmt, ScriptError> {
        let line = self.line();
        let word = match self.peek() {
            Some(Token::Ident(w)) => w.clone(),
            _ => {
                let e = self.expr()?;
                self.expect_newline()?;
                return Ok(Stmt::Expr(e));
            }
        };
        match word.as_str() {
            "def" => {
                self.at += 1;
                let name = self.ident()?;
                self.expect_sym("(")?;
                let mut params = Vec::new();
                while !self.is_sym(")") {
                    let p = self.ident()?;
                    let default = if self.is_sym("=") {
                        self.at += 1;
                        Some(self.expr()?)
                    } else {
                        None
                    };
                    params.push((p, default));
                    if !self.is_sym(")") {
                        self.expect_sym(",")?;
                    }
                }
                self.expect_sym(")")?;
                self.expect_sym(":")?;
                self.expect_newline()?;
                let body = self.block(&["end"])?;
                self.at += 1;
                self.expect_newline()?;
                Ok(Stmt::Def(Function { name, params, body }))
            }
            "if" => {
                self.at += 1;
                let mut branches = Vec::new();
                let cond = self.expr()?;
                self.expect_sym(":")?;
                self.expect_newline()?;
                let body = self.block(&["elif", "else", "end"])?;
                branches.push((cond, body));
                let mut otherwise = Vec::new();
                loop {
                    match self.next() {
                        Some(Token::Ident(w)) if w == "elif" => {
                            let c = self.expr()?;
                            self.expect_sym(":")?;
                            self.expect_newline()?;
                            let b = self.block(&["elif", "else", "end"])?;
                            branches.push((c, b));
                        }
                        Some(Token::Ident(w)) if w == "else" => {
                            self.expect_sym(":")?;
                            self.expect_newline()?;
                            otherwise = self.block(&["end"])?;
                        }
                        Some(Token::Ident(w)) if w == "end" => break,
                        _ => return self.err("expected 'elif', 'else' or 'end'"),
                    }
                }
                self.expect_newline()?;
                Ok(Stmt::If {
                    branches,
                    otherwise,
                })
            }
            "while" => {
                self.at += 1;
                let cond = self.expr()?;
                self.expect_sym(":")?;
                self.expect_newline()?;
                let body = self.block(&["end"])?;
                self.at += 1;
                self.expect_newline()?;
                Ok(Stmt::While { cond, body })
            }
            "return" => {
                self.at += 1;
                let value = if matches!(self.peek(), Some(Token::Newline) | None) {
                    None
                } else {
                    Some(self.expr()?)
                };
                self.expect_newline()?;
                Ok(Stmt::Return(value))
            }
            "halt" | "break" | "continue" => {
                self.at += 1;
                self.expect_newline()?;
                Ok(match word.as_str() {
                    "halt" => Stmt::Halt,
                    "break" => Stmt::Break,
                    _ => Stmt::Continue,
                })
            }
            "thread" | "run" | "kill" | "sec" | "enter_critical" | "exit_critical" | "for" => self
                .err(format!(
                    "'{word}' is outside the URScript subset hoist interprets"
                )),
            "global" | "local" => {
                self.at += 1;
                let scope = if word == "global" {
                    Scope::Global
                } else {
                    Scope::Local
                };
                let name = self.ident()?;
                self.expect_sym("=")?;
                let value = self.expr()?;
                self.expect_newline()?;
                Ok(Stmt::Assign {
                    name,
                    index: None,
                    value,
                    scope,
                    line,
                })
            }
            _ => {
                // Assignment `x = e`, `x[i] = e`, `x += e`, or an expression statement.
                let save = self.at;
                let name = self.ident()?;
                let index = if self.is_sym("[") {
                    self.at += 1;
                    let i = self.expr()?;
                    self.expect_sym("]")?;
                    Some(i)
                } else {
                    None
                };
                for (op, bin) in [("=", None), ("+=", Some("+")), ("-=", Some("-"))] {
                    if self.is_sym(op) {
                        self.at += 1;
                        let rhs = self.expr()?;
                        self.expect_newline()?;
                        let target = match &index {
                            Some(i) => {
                                Expr::Index(Box::new(Expr::Var(name.clone())), Box::new(i.clone()))
                            }
                            None => Expr::Var(name.clone()),
                        };
                        let value = match bin {
                            Some(b) => Expr::Binary(b, Box::new(target), Box::new(rhs)),
                            None => rhs,
                        };
                        return Ok(Stmt::Assign {
                            name,
                            index,
                            value,
                            scope: Scope::Auto,
                            line,
                        });
                    }
                }
                self.at = save;
                let e = self.expr()?;
                self.expect_newline()?;
                Ok(Stmt::Expr(e))
            }
        }
    }

    fn expr(&mut self) -> Result<Expr, ScriptError> {
        self.nested(Self::or)
    }

    // In an operator chain each operand is parsed one level deeper than the one before, so
    // the left-deep tree of `a + b + c + ...` stays within MAX_NESTING.
    fn or(&mut self) -> Result<Expr, ScriptError> {
        let base = self.nesting;
        let mut l = self.and()?;
        while self.is_word("or") {
            self.at += 1;
            self.deeper()?;
            l = Expr::Binary("or", Box::new(l), Box::new(self.and()?));
        }
        self.nesting = base;
        Ok(l)
    }

    fn and(&mut self) -> Result<Expr, ScriptError> {
        let base = self.nesting;
        let mut l = self.not()?;
        while self.is_word("and") {
            self.at += 1;
            self.deeper()?;
            l = Expr::Binary("and", Box::new(l), Box::new(self.not()?));
        }
        self.nesting = base;
        Ok(l)
    }

    fn not(&mut self) -> Result<Expr, ScriptError> {
        if self.is_word("not") {
            self.at += 1;
            let e = self.nested(Self::not)?;
            return Ok(Expr::Unary("not", Box::new(e)));
        }
        self.comparison()
    }

    fn comparison(&mut self) -> Result<Expr, ScriptError> {
        let l = self.sum()?;
        for op in ["==", "!=", "<=", ">=", "<", ">"] {
            if self.is_sym(op) {
                self.at += 1;
                let r = self.sum()?;
                return Ok(Expr::Binary(op, Box::new(l), Box::new(r)));
            }
        }
        Ok(l)
    }

    fn sum(&mut self) -> Result<Expr, ScriptError> {
        let base = self.nesting;
        let mut l = self.product()?;
        loop {
            let op = if self.is_sym("+") {
                "+"
            } else if self.is_sym("-") {
                "-"
            } else {
                self.nesting = base;
                return Ok(l);
            };
            self.at += 1;
            self.deeper()?;
            l = Expr::Binary(op, Box::new(l), Box::new(self.product()?));
        }
    }

    fn product(&mut self) -> Result<Expr, ScriptError> {
        let base = self.nesting;
        let mut l = self.unary()?;
        loop {
            let op = if self.is_sym("*") {
                "*"
            } else if self.is_sym("/") {
                "/"
            } else if self.is_sym("%") {
                "%"
            } else {
                self.nesting = base;
                return Ok(l);
            };
            self.at += 1;
            self.deeper()?;
            l = Expr::Binary(op, Box::new(l), Box::new(self.unary()?));
        }
    }

    fn unary(&mut self) -> Result<Expr, ScriptError> {
        if self.is_sym("-") {
            self.at += 1;
            let e = self.nested(Self::unary)?;
            return Ok(Expr::Unary("-", Box::new(e)));
        }
        if self.is_sym("+") {
            self.at += 1;
            return self.nested(Self::unary);
        }
        self.postfix()
    }

    fn postfix(&mut self) -> Result<Expr, ScriptError> {
        let base = self.nesting;
        let mut e = self.atom()?;
        while self.is_sym("[") {
            self.at += 1;
            self.deeper()?;
            let i = self.expr()?;
            self.expect_sym("]")?;
            e = Expr::Index(Box::new(e), Box::new(i));
        }
        self.nesting = base;
        Ok(e)
    }

    fn items(&mut self) -> Result<Vec<Expr>, ScriptError> {
        let mut items = Vec::new();
        while !self.is_sym("]") {
            items.push(self.expr()?);
            if !self.is_sym("]") {
                self.expect_sym(",")?;
            }
        }
        self.expect_sym("]")?;
        Ok(items)
    }

    fn atom(&mut self) -> Result<Expr, ScriptError> {
        let line = self.line();
        match self.next() {
            Some(Token::Int(i)) => Ok(Expr::Int(i)),
            Some(Token::Float(f)) => Ok(Expr::Float(f)),
            Some(Token::Str(s)) => Ok(Expr::Str(s)),
            Some(Token::PoseOpen) => Ok(Expr::Pose(self.items()?)),
            Some(Token::Sym("[")) => Ok(Expr::List(self.items()?)),
            Some(Token::Sym("(")) => {
                let e = self.expr()?;
                self.expect_sym(")")?;
                Ok(e)
            }
            Some(Token::Ident(w)) if w == "True" => Ok(Expr::Bool(true)),
            Some(Token::Ident(w)) if w == "False" => Ok(Expr::Bool(false)),
            Some(Token::Ident(name)) => {
                if !self.is_sym("(") {
                    return Ok(Expr::Var(name));
                }
                self.at += 1;
                let mut args = Vec::new();
                let mut kwargs = Vec::new();
                while !self.is_sym(")") {
                    let keyword = match (self.peek(), self.toks.get(self.at + 1).map(|t| &t.token))
                    {
                        (Some(Token::Ident(k)), Some(Token::Sym("="))) => Some(k.clone()),
                        _ => None,
                    };
                    if let Some(k) = keyword {
                        self.at += 2;
                        kwargs.push((k, self.expr()?));
                    } else {
                        if !kwargs.is_empty() {
                            return self.err("positional argument after a keyword argument");
                        }
                        args.push(self.expr()?);
                    }
                    if !self.is_sym(")") {
                        self.expect_sym(",")?;
                    }
                }
                self.expect_sym(")")?;
                Ok(Expr::Call {
                    name,
                    args,
                    kwargs,
                    line,
                })
            }
            other => {
                self.at -= 1;
                self.err(format!("unexpected {other:?}"))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_control_program() {
        let src = crate::script::CONTROL_PROGRAM;
        let program = parse(&crate::script::ControlProgramParams::default().render(src)).unwrap();
        assert!(matches!(&program.body[0], Stmt::Def(f) if f.name == "hoist_control"));
    }

    #[test]
    fn syntax_errors_name_the_line() {
        let err = parse("def f():\n  x = (1 +\nend\n").unwrap_err();
        assert!(matches!(err, ScriptError::Syntax { line: 2, .. }), "{err}");
        let err = parse("def f():\n  thread t():\n  end\nend\n").unwrap_err();
        assert!(
            err.to_string().contains("outside the URScript subset"),
            "{err}"
        );
        assert!(parse("def f():\n  x = 1\n").is_err());
    }
}
