//! JUnit XML, as CI systems read it (`--format junit` of `validate` and `test`): one
//! `<testsuite>` with a `<testcase>` per file or scenario, `<failure>` for what failed and
//! `<error>` for what could not run.

use std::fmt::Write;

/// How one case ended.
pub enum CaseOutcome {
    Passed,
    /// A short message and the details.
    Failed(String, String),
    Errored(String, String),
}

pub struct Case {
    pub name: String,
    pub classname: String,
    pub time_s: f64,
    pub outcome: CaseOutcome,
    /// Printed as `<system-out>` (warnings of a case that passed, say).
    pub output: String,
}

fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            // XML 1.0 allows no other control characters.
            '\n' | '\t' | '\r' => out.push(c),
            c if (c as u32) < 0x20 => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

/// The document for `cases` in a suite named `suite`.
pub fn document(suite: &str, cases: &[Case]) -> String {
    let failures = cases
        .iter()
        .filter(|c| matches!(c.outcome, CaseOutcome::Failed(..)))
        .count();
    let errors = cases
        .iter()
        .filter(|c| matches!(c.outcome, CaseOutcome::Errored(..)))
        .count();
    let time: f64 = cases.iter().map(|c| c.time_s).sum();
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        out,
        "<testsuites name=\"{0}\" tests=\"{1}\" failures=\"{failures}\" errors=\"{errors}\" time=\"{time:.3}\">\n  <testsuite name=\"{0}\" tests=\"{1}\" failures=\"{failures}\" errors=\"{errors}\" time=\"{time:.3}\">",
        esc(suite),
        cases.len()
    );
    for c in cases {
        let _ = write!(
            out,
            "    <testcase name=\"{}\" classname=\"{}\" time=\"{:.3}\"",
            esc(&c.name),
            esc(&c.classname),
            c.time_s
        );
        let body = match &c.outcome {
            CaseOutcome::Passed => String::new(),
            CaseOutcome::Failed(m, d) => format!(
                "      <failure message=\"{}\">{}</failure>\n",
                esc(m),
                esc(d)
            ),
            CaseOutcome::Errored(m, d) => {
                format!("      <error message=\"{}\">{}</error>\n", esc(m), esc(d))
            }
        };
        let sysout = if c.output.is_empty() {
            String::new()
        } else {
            format!("      <system-out>{}</system-out>\n", esc(&c.output))
        };
        if body.is_empty() && sysout.is_empty() {
            out.push_str("/>\n");
        } else {
            let _ = write!(out, ">\n{body}{sysout}    </testcase>\n");
        }
    }
    out.push_str("  </testsuite>\n</testsuites>\n");
    out
}
