//! URScript a client may send that once killed the fake (issue 16, case 2): the parser and the
//! interpreter recursed once per nesting level with no bound, so 1000 nested parentheses, a
//! 3000-term `1+1+…`, 100k `[` or 2000 nested `if` blocks overflowed the stack of the script
//! server's thread and took every port down with it. Now nesting is bounded at parse time
//! (`MAX_NESTING`), calls and values at run time, and the fake stays up.

use std::io::{Read, Write};
use std::net::{IpAddr, SocketAddr, TcpStream};
use std::time::Duration;

use hoist_ur3e::fake::state::MAX_TEXT_BYTES;
use hoist_ur3e::urscript::interpreter::{MAX_CALL_DEPTH, MAX_VALUE_BYTES, MAX_VARIABLES};
use hoist_ur3e::urscript::parser::MAX_NESTING;
use hoist_ur3e::urscript::{Interpreter, Machine, ScriptError, Value, parse};

use crate::common::{LOCALHOST, fake};

/// A machine with no builtins but `textmsg`, and a statement budget standing in for the
/// controller's cycle limit.
struct Bare {
    steps: u64,
}

impl Machine for Bare {
    fn step(&mut self) -> Result<(), ScriptError> {
        self.steps += 1;
        if self.steps > 1_000_000 {
            return Err(ScriptError::Stopped("statement budget".into()));
        }
        Ok(())
    }

    fn call(&mut self, name: &str, _: &[Value], _: usize) -> Option<Result<Value, ScriptError>> {
        (name == "textmsg").then_some(Ok(Value::None))
    }
}

/// Run `src` on a thread with the fake's program stack, as the fake does.
fn run(src: &str) -> Result<(), ScriptError> {
    let src = src.to_owned();
    std::thread::Builder::new()
        .stack_size(hoist_ur3e::fake::PROGRAM_STACK_BYTES)
        .spawn(move || {
            let program = parse(&src)?;
            Interpreter::new(&mut Bare { steps: 0 }).run(&program)
        })
        .unwrap()
        .join()
        .expect("the interpreter does not crash")
}

fn refused_as_too_deep(src: &str) {
    // Parsed on a default-sized (2 MiB) thread, like the script server's connection threads.
    let src = src.to_owned();
    let err = std::thread::spawn(move || parse(&src).unwrap_err())
        .join()
        .expect("the parser does not crash");
    assert!(
        err.to_string().contains("nested deeper than"),
        "{}",
        err.to_string().chars().take(200).collect::<String>()
    );
}

#[test]
fn deep_nesting_is_a_syntax_error_not_a_stack_overflow() {
    refused_as_too_deep(&format!("x = {}1{}\n", "(".repeat(1000), ")".repeat(1000)));
    refused_as_too_deep(&format!("x = 1{}\n", "+1".repeat(3000)));
    refused_as_too_deep(&format!("x = {}\n", "[".repeat(100_000)));
    refused_as_too_deep(&format!("x = {}1\n", "-".repeat(5000)));
    refused_as_too_deep(&format!("x = {}True\n", "not ".repeat(5000)));
    refused_as_too_deep(&format!("x = a{}\n", "[0]".repeat(5000)));
    refused_as_too_deep(&format!("x = True{}\n", " and True".repeat(3000)));
    let mut ifs = String::from("def p():\n");
    for _ in 0..2000 {
        ifs.push_str("if True:\n");
    }
    for _ in 0..2000 {
        ifs.push_str("end\n");
    }
    ifs.push_str("end\n");
    refused_as_too_deep(&ifs);
}

#[test]
fn nesting_within_the_limit_parses_and_runs() {
    let depth = MAX_NESTING / 2;
    let src = format!("x = {}1{}\n", "(".repeat(depth), ")".repeat(depth));
    run(&src).unwrap();
    let src = format!("x = 1{}\n", "+1".repeat(MAX_NESTING / 2));
    run(&src).unwrap();
}

#[test]
fn the_deepest_program_fits_the_program_thread() {
    // Every call at the nesting limit, recursing to the call-depth limit: the worst stack a
    // program can ask for.
    let depth = MAX_NESTING - 8;
    let deep = format!("{}n{}", "(".repeat(depth), ")".repeat(depth));
    let src = format!(
        "def f(n):\n  if n > 0:\n    return f({deep} - 1)\n  end\n  return 0\nend\nf({})\n",
        MAX_CALL_DEPTH - 2
    );
    run(&src).unwrap();
    let err = run("def f(n):\n  return f(n + 1)\nend\nf(0)\n").unwrap_err();
    assert!(err.to_string().contains("deeper than"), "{err}");
}

#[test]
fn runtime_growth_and_overflow_are_errors() {
    let err = run("s = \"ab\"\nwhile True:\n  s = s + s\nend\n").unwrap_err();
    assert!(err.to_string().contains("larger than"), "{err}");
    let err = run("a = [0, 0]\nwhile True:\n  a[0] = a\nend\n").unwrap_err();
    assert!(err.to_string().contains("larger than"), "{err}");
    let err = run("s = \"abcdefgh\"\nwhile True:\n  s = s + s\nend\n").unwrap_err();
    assert!(
        err.to_string().contains(&MAX_VALUE_BYTES.to_string()),
        "{err}"
    );
    let err = run("x = 9223372036854775807 + 1\n").unwrap_err();
    assert!(err.to_string().contains("overflow"), "{err}");
    let err = run("x = -9223372036854775807 - 1\ny = x % -1\n").unwrap_err();
    assert!(err.to_string().contains("overflow"), "{err}");
    let mut many = String::new();
    for i in 0..=MAX_VARIABLES {
        many.push_str(&format!("v{i} = {i}\n"));
    }
    let err = run(&many).unwrap_err();
    assert!(err.to_string().contains("variables"), "{err}");
}

/// What the fake says about programs, and whether its RTDE port still answers.
fn still_serving(f: &hoist_ur3e::FakeController) {
    let addr = SocketAddr::new(IpAddr::from(LOCALHOST), f.ports().rtde);
    let c = hoist_ur3e::rtde::RtdeClient::connect(addr, Duration::from_secs(2))
        .expect("the fake's RTDE port still serves");
    assert_eq!(c.controller_version().major, 5);
}

#[test]
fn the_fake_survives_hostile_programs_and_says_why() {
    let f = fake();
    let addr = SocketAddr::new(IpAddr::from(LOCALHOST), f.ports().secondary);
    for text in [
        format!("x = {}1{}\n", "(".repeat(1000), ")".repeat(1000)),
        format!("x = 1{}\n", "+1".repeat(3000)),
        format!("x = {}\n", "[".repeat(100_000)),
    ] {
        let mut s = TcpStream::connect(addr).unwrap();
        s.write_all(text.as_bytes()).unwrap();
        drop(s);
    }
    assert!(
        f.wait_until(Duration::from_secs(5), |_| true)
            && (0..100).any(|_| {
                std::thread::sleep(Duration::from_millis(20));
                f.log()
                    .iter()
                    .filter(|l| l.contains("nested deeper than"))
                    .count()
                    == 3
            }),
        "{:?}",
        f.log()
    );
    assert!(f.log().iter().all(|l| l.len() <= MAX_TEXT_BYTES + 32));
    still_serving(&f);
}

#[test]
fn an_unclosed_program_is_refused_at_the_size_limit() {
    let f = fake();
    let addr = SocketAddr::new(IpAddr::from(LOCALHOST), f.ports().secondary);
    let mut s = TcpStream::connect(addr).unwrap();
    s.set_write_timeout(Some(Duration::from_secs(5))).unwrap();
    s.write_all(b"def endless():\n").unwrap();
    let line = "  x = 1\n".repeat(8192);
    let mut sent = 0usize;
    // The fake closes the connection once the program passes its limit; writing then fails.
    while sent < 4 * hoist_ur3e::fake::MAX_PROGRAM_BYTES {
        if s.write_all(line.as_bytes()).is_err() {
            break;
        }
        sent += line.len();
    }
    s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
    let mut rest = Vec::new();
    let closed = matches!(s.read_to_end(&mut rest), Ok(_) | Err(_));
    assert!(closed);
    assert!(
        (0..100).any(|_| {
            std::thread::sleep(Duration::from_millis(20));
            f.log().iter().any(|l| l.contains("longer than"))
        }),
        "{:?}",
        f.log()
    );
    still_serving(&f);
}
