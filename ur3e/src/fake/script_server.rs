//! The fake's script ports: secondary (30002) and real-time (30003) interfaces accept URScript
//! text (URScript manual, "Connecting to URControl": a program sent as `def name(): ... end`
//! replaces the running program; a single line outside a `def` runs as a one-line program).
//!
//! The real interfaces also stream robot-state packages (primary protocol) to the client; the
//! fake does not: hoist reads state over RTDE only.

use std::io::Read;
use std::net::{TcpListener, TcpStream};
use std::sync::Arc;
use std::time::Duration;

use crate::fake::accept::{accept, is_timeout};
use crate::fake::program;
use crate::fake::state::Shared;
use crate::rtde::MessageLevel;

pub fn serve(listener: TcpListener, shared: Arc<Shared>) {
    accept(listener, shared, "fake-ur-script", connection);
}

/// The longest program the fake takes (bytes): hoist's control program is about 10 KB.
pub const MAX_PROGRAM_BYTES: usize = 1 << 20;

/// Splits incoming text into whole programs.
#[derive(Debug, Default)]
pub struct ProgramSplitter {
    pending: String,
    current: Vec<String>,
    /// Bytes in `current`.
    current_bytes: usize,
    depth: i32,
}

impl ProgramSplitter {
    /// Feed text; returns the programs completed by it, or why the client's text is refused (a
    /// program, or a line, longer than [`MAX_PROGRAM_BYTES`]).
    pub fn feed(&mut self, text: &str) -> Result<Vec<String>, String> {
        self.pending.push_str(text);
        if self.current_bytes + self.pending.len() > MAX_PROGRAM_BYTES {
            let bytes = self.current_bytes + self.pending.len();
            *self = ProgramSplitter::default();
            return Err(format!(
                "a program of more than {bytes} bytes is longer than {MAX_PROGRAM_BYTES}"
            ));
        }
        let mut done = Vec::new();
        while let Some(nl) = self.pending.find('\n') {
            let line: String = self.pending.drain(..=nl).collect();
            let code = line.split('#').next().unwrap_or("").trim();
            if code.is_empty() && self.current.is_empty() {
                continue;
            }
            self.current_bytes += line.len();
            self.current.push(line.trim_end().to_owned());
            let word = code
                .split(|c: char| !c.is_alphanumeric() && c != '_')
                .next()
                .unwrap_or("");
            if code.ends_with(':') && word != "elif" && word != "else" {
                self.depth += 1;
            } else if word == "end" {
                self.depth -= 1;
            }
            if self.depth <= 0 {
                self.depth = 0;
                done.push(self.current.join("\n") + "\n");
                self.current.clear();
                self.current_bytes = 0;
            }
        }
        Ok(done)
    }
}

fn connection(mut stream: TcpStream, shared: Arc<Shared>) {
    let _ = stream.set_read_timeout(Some(Duration::from_millis(50)));
    let generation = shared.lock().drop_gen;
    let mut splitter = ProgramSplitter::default();
    let mut buf = [0u8; 4096];
    loop {
        {
            let s = shared.lock();
            if s.closes(generation) {
                let _ = stream.shutdown(std::net::Shutdown::Both);
                return;
            }
        }
        let n = match stream.read(&mut buf) {
            Ok(0) => return,
            Ok(n) => n,
            Err(e) if is_timeout(&e) => continue,
            Err(_) => return,
        };
        match splitter.feed(&String::from_utf8_lossy(&buf[..n])) {
            Ok(programs) => {
                for text in programs {
                    run(&shared, &text);
                }
            }
            Err(why) => {
                shared.lock().message(MessageLevel::Error, why);
                let _ = stream.shutdown(std::net::Shutdown::Both);
                return;
            }
        }
    }
}

/// Compile and start one program text.
pub fn run(shared: &Arc<Shared>, text: &str) {
    let name = text
        .trim_start()
        .strip_prefix("def ")
        .and_then(|r| r.split('(').next())
        .unwrap_or("one-line program")
        .trim()
        .to_owned();
    match crate::urscript::parse(text) {
        Ok(p) => {
            let _ = program::start(shared, name, p);
        }
        Err(e) => shared
            .lock()
            .message(MessageLevel::Error, format!("compile error in {name}: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splits_programs_and_one_liners() {
        let mut s = ProgramSplitter::default();
        assert!(s.feed("def a():\n  if x:\n").unwrap().is_empty());
        let done = s
            .feed("    y = 1\n  else:\n    y = 2\n  end\nend\nstopj(2)\n")
            .unwrap();
        assert_eq!(done.len(), 2);
        assert!(done[0].starts_with("def a():") && done[0].ends_with("end\n"));
        assert_eq!(done[1], "stopj(2)\n");
    }

    #[test]
    fn an_endless_program_or_line_is_refused_not_kept() {
        let mut s = ProgramSplitter::default();
        let chunk = "x".repeat(4096);
        let mut fed = 0;
        let why = loop {
            match s.feed(&chunk) {
                Ok(_) => fed += chunk.len(),
                Err(why) => break why,
            }
            assert!(fed <= MAX_PROGRAM_BYTES, "kept {fed} bytes");
        };
        assert!(why.contains("longer than"), "{why}");
        let mut s = ProgramSplitter::default();
        s.feed("def a():\n").unwrap();
        let body = "  y = 1\n".repeat(1000);
        let why = (0..200).find_map(|_| s.feed(&body).err()).expect("refused");
        assert!(why.contains("longer than"), "{why}");
        // The splitter is usable again after a refusal.
        assert_eq!(s.feed("stopj(2)\n").unwrap(), ["stopj(2)\n"]);
    }
}
