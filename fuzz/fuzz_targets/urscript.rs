//! Any bytes as a URScript program, as a client may send to the fake's script ports: parse,
//! then run on a machine with a statement budget, on a thread with the fake's program stack.
//! Must never panic, overflow its stack or run out of memory (errors are fine).
#![no_main]

use hoist_ur3e::urscript::{Interpreter, Machine, ScriptError, Value, parse};
use libfuzzer_sys::fuzz_target;

/// Builtins answer None; the budget stands in for the controller's cycle limit.
struct Budget(u32);

impl Machine for Budget {
    fn step(&mut self) -> Result<(), ScriptError> {
        self.0 = self.0.checked_sub(1).ok_or(ScriptError::Stopped("budget".into()))?;
        Ok(())
    }

    fn call(&mut self, _: &str, _: &[Value], _: usize) -> Option<Result<Value, ScriptError>> {
        Some(Ok(Value::None))
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let text = text.to_owned();
    std::thread::Builder::new()
        .stack_size(hoist_ur3e::fake::PROGRAM_STACK_BYTES)
        .spawn(move || {
            if let Ok(program) = parse(&text) {
                let _ = Interpreter::new(&mut Budget(20_000)).run(&program);
            }
        })
        .unwrap()
        .join()
        .unwrap();
});
