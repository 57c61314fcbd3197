//! What a tree file and its includes may be (issue 16, cases 7 and 9): `<include
//! path="/dev/zero">` once grew without limit, a FIFO blocked forever, include cycles were
//! accepted silently and absolute paths and `../` escapes were followed; a bad UTF-8 byte was
//! reported at 1:1 and a tree nested too deeply at its root. Files are now read only if regular
//! and bounded, includes only inside the top file's directory (or under an allowed one), a
//! cycle is reported at the include that closes it, and both errors point where they are.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use hoist_engine::document::MAX_FILE_BYTES;
use hoist_engine::{TreeFiles, Value};

const LEAF: &str = "<BehaviorTree ID=\"Leaf\"><AlwaysSuccess/></BehaviorTree>";

fn tree(includes: &[&str], body: &str) -> String {
    let inc: String = includes
        .iter()
        .map(|p| format!("<include path=\"{p}\"/>"))
        .collect();
    format!("<root BTCPP_format=\"4\">\n  {inc}\n  {body}\n</root>\n")
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::create_dir_all(p.parent().unwrap()).unwrap();
    std::fs::write(&p, text).unwrap();
    p
}

fn load(path: &Path, allowed: &[PathBuf]) -> Result<TreeFiles, String> {
    TreeFiles::load_allowing(path, allowed).map_err(|d| d.to_string())
}

#[test]
fn an_include_cycle_is_reported_where_it_closes() {
    let d = tempfile::tempdir().unwrap();
    let a = write(
        d.path(),
        "a.xml",
        &tree(
            &["b.xml"],
            "<BehaviorTree ID=\"M\"><SubTree ID=\"Leaf\"/></BehaviorTree>",
        ),
    );
    write(d.path(), "b.xml", &tree(&["a.xml"], LEAF));
    let err = load(&a, &[]).unwrap_err();
    assert!(
        err.ends_with("b.xml:2:3: include \"a.xml\": include cycle: a.xml -> b.xml -> a.xml"),
        "{err}"
    );
    // A file including itself.
    let s = write(d.path(), "self.xml", &tree(&["self.xml"], LEAF));
    let err = load(&s, &[]).unwrap_err();
    assert!(err.contains("include cycle: self.xml -> self.xml"), "{err}");
}

#[test]
fn a_diamond_is_not_a_cycle() {
    let d = tempfile::tempdir().unwrap();
    let top = write(
        d.path(),
        "top.xml",
        &tree(
            &["l.xml", "r.xml"],
            "<BehaviorTree ID=\"M\"><SubTree ID=\"Leaf\"/></BehaviorTree>",
        ),
    );
    write(
        d.path(),
        "l.xml",
        &tree(
            &["leaf.xml"],
            "<BehaviorTree ID=\"L\"><SubTree ID=\"Leaf\"/></BehaviorTree>",
        ),
    );
    write(
        d.path(),
        "r.xml",
        &tree(
            &["leaf.xml"],
            "<BehaviorTree ID=\"R\"><SubTree ID=\"Leaf\"/></BehaviorTree>",
        ),
    );
    write(d.path(), "leaf.xml", &tree(&[], LEAF));
    let files = load(&top, &[]).expect("a diamond loads");
    assert_eq!(files.docs.len(), 4, "leaf.xml is read once");
}

#[test]
fn includes_stay_inside_the_tree_directory_unless_allowed() {
    let d = tempfile::tempdir().unwrap();
    let lib = write(d.path(), "lib/leaf.xml", &tree(&[], LEAF));
    let body = "<BehaviorTree ID=\"M\"><SubTree ID=\"Leaf\"/></BehaviorTree>";
    let up = write(d.path(), "trees/up.xml", &tree(&["../lib/leaf.xml"], body));
    let abs = write(
        d.path(),
        "trees/abs.xml",
        &tree(&[lib.to_str().unwrap()], body),
    );
    let etc = write(d.path(), "trees/etc.xml", &tree(&["/etc/passwd"], body));
    for top in [&up, &abs] {
        let err = load(top, &[]).unwrap_err();
        assert!(
            err.contains("is outside the tree's directory") && err.contains("--allow-path"),
            "{err}"
        );
        load(top, &[d.path().join("lib")]).expect("allowed by --allow-path");
    }
    let err = load(&etc, &[d.path().join("lib")]).unwrap_err();
    assert!(err.contains("/etc/passwd is outside"), "{err}");
    // A missing file inside the directory is missing, not outside.
    let missing = write(
        d.path(),
        "trees/missing.xml",
        &tree(&["nowhere/none.xml"], body),
    );
    let err = load(&missing, &[]).unwrap_err();
    assert!(
        err.contains("include \"nowhere/none.xml\": cannot read the file: No such file"),
        "{err}"
    );
    // Below the tree's own directory is inside it.
    let sub = write(d.path(), "trees/sub/leaf.xml", &tree(&[], LEAF));
    let down = write(d.path(), "trees/down.xml", &tree(&["sub/leaf.xml"], body));
    assert!(sub.exists());
    load(&down, &[]).expect("a subdirectory is inside");
    // A symbolic link pointing out is followed to where it points.
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&lib, d.path().join("trees/link.xml")).unwrap();
        let via = write(d.path(), "trees/via.xml", &tree(&["link.xml"], body));
        let err = load(&via, &[]).unwrap_err();
        assert!(err.contains("is outside the tree's directory"), "{err}");
    }
}

#[test]
fn devices_fifos_and_huge_files_are_refused_at_once() {
    let d = tempfile::tempdir().unwrap();
    let body = "<BehaviorTree ID=\"M\"><AlwaysSuccess/></BehaviorTree>";
    let dir = d.path().to_path_buf();
    // /dev/zero from an allowed /dev: not a regular file (it was read without end).
    let zero = write(&dir, "zero.xml", &tree(&["/dev/zero"], body));
    let began = Instant::now();
    let err = load(&zero, &[PathBuf::from("/dev")]).unwrap_err();
    assert!(
        err.contains("include \"/dev/zero\": cannot read the file: not a regular file"),
        "{err}"
    );
    assert!(TreeFiles::load(Path::new("/dev/zero")).is_err());
    // A FIFO nobody writes to (opening it would block forever).
    let fifo = dir.join("fifo.xml");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if made.is_ok_and(|s| s.success()) {
        let top = write(&dir, "fifo_top.xml", &tree(&["fifo.xml"], body));
        let err = load(&top, &[]).unwrap_err();
        assert!(err.contains("not a regular file"), "{err}");
        assert!(load(&fifo, &[]).unwrap_err().contains("not a regular file"));
    }
    // Larger than the limit, even though it is regular.
    let big = dir.join("big.xml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(MAX_FILE_BYTES + 1).unwrap();
    let top = write(&dir, "big_top.xml", &tree(&["big.xml"], body));
    let err = load(&top, &[]).unwrap_err();
    assert!(err.contains("larger than the"), "{err}");
    assert!(
        began.elapsed() < Duration::from_secs(5),
        "{:?}",
        began.elapsed()
    );
}

#[test]
fn a_bad_utf8_byte_is_located() {
    let d = tempfile::tempdir().unwrap();
    let p = d.path().join("t.xml");
    let mut bytes =
        b"<root BTCPP_format=\"4\">\n  <BehaviorTree ID=\"M\">\n    <Sequence name=\"ab".to_vec();
    bytes.extend([0xff, b'"', b'/', b'>']);
    bytes.extend(b"\n  </BehaviorTree>\n</root>\n");
    std::fs::write(&p, bytes).unwrap();
    let err = load(&p, &[]).unwrap_err();
    assert!(
        err.ends_with("t.xml:3:23: not UTF-8 text: the byte here is not part of a UTF-8 character"),
        "{err}"
    );
}

#[test]
fn a_tree_too_deep_is_reported_where_it_crosses_the_limit() {
    let n = 200;
    let mut xml = String::from("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n");
    for _ in 0..n {
        xml.push_str("<Inverter>\n");
    }
    xml.push_str("<AlwaysSuccess/>\n");
    for _ in 0..n {
        xml.push_str("</Inverter>\n");
    }
    xml.push_str("</BehaviorTree></root>\n");
    let err = TreeFiles::from_text(&xml, "t.xml".as_ref(), hoist_engine::Format::Xml)
        .map(|_| ())
        .unwrap_err()
        .to_string();
    // Line 2 holds the root (level 0); the first element past 128 levels below it is on line
    // 2 + 129, not the root the message once pointed at.
    assert!(
        err.starts_with("t.xml:131:1: the tree is nested deeper than 128 levels"),
        "{err}"
    );
    // The YAML spelling points at the node past the limit too (here on one line: the 130th
    // `Inverter`, at column 5 + 11 · 129).
    let n = 140;
    let yaml = format!(
        "BTCPP_format: 4\ntrees:\n  M:\n    {}AlwaysSuccess{}\n",
        "Inverter: [".repeat(n),
        "]".repeat(n)
    );
    let err = TreeFiles::from_text(&yaml, "t.yaml".as_ref(), hoist_engine::Format::Yaml)
        .map(|_| ())
        .unwrap_err()
        .to_string();
    assert_eq!(
        err,
        format!(
            "t.yaml:4:{}: the tree is nested deeper than 128 levels: this node is past the limit",
            5 + 11 * 129
        )
    );
}

#[test]
fn integer_ports_read_plain_decimals_only() {
    use hoist_engine::PortValue;
    for bad in ["0x3", " 3", "3 ", "+3", "3.0", "", "-", "1e3", "٣"] {
        let e = <i32 as PortValue>::parse(bad).unwrap_err();
        assert!(e.contains("is not an integer"), "{bad:?}: {e}");
    }
    assert_eq!(<i32 as PortValue>::parse("-3"), Ok(-3));
    assert_eq!(<u64 as PortValue>::parse("3"), Ok(3));
    let e = <u64 as PortValue>::parse("18446744073709551615").unwrap_err();
    assert!(
        e.contains("out of range") && !e.contains("not an integer"),
        "{e}"
    );
    let e = <i32 as PortValue>::parse("3000000000").unwrap_err();
    assert_eq!(
        e,
        "3000000000 is out of range for int (-2147483648 to 2147483647)"
    );
    let e = <u32 as PortValue>::parse("-1").unwrap_err();
    assert_eq!(e, "-1 is out of range for unsigned int (0 to 4294967295)");
    // Strings on the blackboard convert the same way.
    assert!(<i32 as PortValue>::from_value(&Value::Str(" 3".into())).is_err());
    for bad in [" 1.5", "+1.5", "nan", "inf", "-inf", "1e999", "1.5x"] {
        assert!(<f64 as PortValue>::parse(bad).is_err(), "{bad:?}");
    }
    assert_eq!(<f64 as PortValue>::parse("-1.5e2"), Ok(-150.0));
}
