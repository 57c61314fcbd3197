//! Tokens of the scripting language.

use super::parse_error::ParseError;

#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    Int(i64),
    Real(f64),
    Str(String),
    Ident(String),
    True,
    False,
    /// Operators and punctuation, as written.
    Op(&'static str),
    Semi,
    End,
}

/// A token and the column (0-based, in characters) where it starts.
#[derive(Clone, Debug)]
pub struct Token {
    pub tok: Tok,
    pub col: usize,
}

// Longest first, so `:=` wins over `:` and `..` over `.`.
const OPS: &[&str] = &[
    ":=", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", "..", "=", "<", ">", "+",
    "-", "*", "/", "&", "|", "^", "~", "!", "?", ":", "(", ")",
];

fn is_ident_start(c: char) -> bool {
    c.is_alphabetic() || c == '_' || c == '@'
}

fn is_ident_continue(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

pub fn tokenize(src: &str) -> Result<Vec<Token>, ParseError> {
    let chars: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c.is_whitespace() || (c == '\\' && chars.get(i + 1) == Some(&'\n')) {
            i += 1;
            continue;
        }
        let col = i;
        if c == ';' {
            out.push(Token {
                tok: Tok::Semi,
                col,
            });
            i += 1;
            continue;
        }
        if c == '\'' || c == '"' {
            let end = chars[i + 1..]
                .iter()
                .position(|&d| d == c)
                .ok_or_else(|| ParseError::new(col, "unterminated string literal"))?;
            let s: String = chars[i + 1..i + 1 + end].iter().collect();
            out.push(Token {
                tok: Tok::Str(s),
                col,
            });
            i += end + 2;
            continue;
        }
        if c.is_ascii_digit() {
            let (tok, len) = number(&chars[i..], col)?;
            out.push(Token { tok, col });
            i += len;
            continue;
        }
        if is_ident_start(c) {
            let len = chars[i..]
                .iter()
                .skip(1)
                .take_while(|&&d| is_ident_continue(d))
                .count()
                + 1;
            let word: String = chars[i..i + len].iter().collect();
            let tok = match word.as_str() {
                "true" => Tok::True,
                "false" => Tok::False,
                w if w.starts_with("true") || w.starts_with("false") => {
                    // BT.CPP's grammar reads `trueish` as `true` + `ish` and fails: refuse
                    // it at load time rather than accept a tree BT.CPP rejects.
                    return Err(ParseError::new(
                        col,
                        format!(
                            "identifier \"{w}\" starts with a boolean literal (BT.CPP cannot parse it)"
                        ),
                    ));
                }
                _ => Tok::Ident(word),
            };
            out.push(Token { tok, col });
            i += len;
            continue;
        }
        let rest: String = chars[i..chars.len().min(i + 2)].iter().collect();
        match OPS.iter().find(|op| rest.starts_with(**op)) {
            Some(op) => {
                out.push(Token {
                    tok: Tok::Op(op),
                    col,
                });
                i += op.chars().count();
            }
            None => return Err(ParseError::new(col, format!("unexpected character '{c}'"))),
        }
    }
    out.push(Token {
        tok: Tok::End,
        col: chars.len(),
    });
    Ok(out)
}

/// An integer (decimal or 0x hex) or a real (`1.5`, `2e3`, `1.5e-3`); a letter or a second
/// period right after it is an error, as in BT.CPP's grammar.
fn number(c: &[char], col: usize) -> Result<(Tok, usize), ParseError> {
    let digits = |from: usize| c[from..].iter().take_while(|d| d.is_ascii_digit()).count();
    let suffix_error = |at: usize, what: &str| -> Result<(), ParseError> {
        match c.get(at) {
            Some(&d) if d == '.' || d.is_alphabetic() || d == '_' => Err(ParseError::new(
                col,
                format!("invalid suffix on {what} literal"),
            )),
            _ => Ok(()),
        }
    };
    if c[0] == '0' && matches!(c.get(1), Some('x') | Some('X')) {
        let n = c[2..].iter().take_while(|d| d.is_ascii_hexdigit()).count();
        let text: String = c[2..2 + n].iter().collect();
        let v = i64::from_str_radix(&text, 16)
            .map_err(|_| ParseError::new(col, "invalid hexadecimal literal"))?;
        suffix_error(2 + n, "integer")?;
        return Ok((Tok::Int(v), 2 + n));
    }
    let mut len = digits(0);
    let mut real = false;
    if c.get(len) == Some(&'.') && c.get(len + 1).is_some_and(|d| d.is_ascii_digit()) {
        real = true;
        len += 1 + digits(len + 1);
    }
    if matches!(c.get(len), Some('e') | Some('E')) {
        let mut j = len + 1;
        if matches!(c.get(j), Some('+') | Some('-')) {
            j += 1;
        }
        let n = digits(j);
        if n > 0 {
            real = true;
            len = j + n;
        }
    }
    let text: String = c[..len].iter().collect();
    // `1..2` is `1 .. 2`? No: BT.CPP rejects a period right after a number.
    if real {
        suffix_error(len, "double")?;
        let v = text
            .parse::<f64>()
            .map_err(|_| ParseError::new(col, "invalid number"))?;
        Ok((Tok::Real(v), len))
    } else {
        suffix_error(len, "integer")?;
        let v = text
            .parse::<i64>()
            .map_err(|_| ParseError::new(col, "integer literal out of range"))?;
        Ok((Tok::Int(v), len))
    }
}
