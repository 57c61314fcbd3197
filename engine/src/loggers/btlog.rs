//! `.btlog` files, BT.CPP's FileLogger2 format, which Groot2 replays: the magic
//! `BTCPP4-FileLogger2`, the format version (1), the tree XML's length (i32) and the XML (see
//! [`tree_xml`](super::tree_xml)), the first timestamp (i64, microseconds since the Unix
//! epoch), then one 9-byte transition per status change (microseconds since the first
//! timestamp in 6 bytes, the node's uid, its new status). Little-endian throughout.
//!
//! [`BtlogWriter`] is an [`Observer`] that writes one; [`Btlog::parse`] reads one back (ours or
//! BT.CPP's). Times are on the tree's clock: a simulated run's log replays in simulated time.

use std::io::{self, Write};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use crate::error::BtlogError;
use crate::observer::{Observer, Transition};
use crate::registry::Registry;
use crate::status::NodeStatus;
use crate::tree::Tree;

use super::groot2::protocol::{
    TRANSITION_LEN, decode_status, decode_transition, encode_transition,
};
use super::tree_xml::tree_xml;

/// The first bytes of every `.btlog` file.
pub const MAGIC: &[u8] = b"BTCPP4-FileLogger2";
/// The format version after the magic.
pub const VERSION: u8 = 1;

/// Writes a tree's transitions as a `.btlog` file. Write errors are kept and returned by
/// [`finish`](Self::finish); the tree keeps running.
pub struct BtlogWriter<W: Write + Send> {
    out: W,
    /// uid of each node, by node index.
    uids: Vec<u16>,
    /// The tree clock's time when the log began.
    origin: Duration,
    buf: Vec<u8>,
    error: Option<io::Error>,
}

impl<W: Write + Send> BtlogWriter<W> {
    /// Write the header for `tree` (its XML with the models of `registry`, see
    /// [`tree_xml`]) and start logging from the tree clock's present time.
    pub fn new(mut out: W, tree: &Tree, registry: &Registry) -> io::Result<Self> {
        let xml = tree_xml(tree, registry);
        let len = i32::try_from(xml.len())
            .map_err(|_| io::Error::new(io::ErrorKind::InvalidInput, "tree XML over 2 GiB"))?;
        let now_usec = SystemTime::now()
            .duration_since(UNIX_EPOCH)
            .map(|d| d.as_micros() as i64)
            .unwrap_or(0);
        out.write_all(MAGIC)?;
        out.write_all(&[VERSION])?;
        out.write_all(&len.to_le_bytes())?;
        out.write_all(xml.as_bytes())?;
        out.write_all(&now_usec.to_le_bytes())?;
        Ok(BtlogWriter {
            out,
            uids: tree.nodes().map(|n| tree.uid(n.id)).collect(),
            origin: tree.clock().now(),
            buf: Vec::with_capacity(TRANSITION_LEN),
            error: None,
        })
    }

    /// Flush and return the first write error, if any.
    pub fn finish(mut self) -> io::Result<W> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write + Send> Observer for BtlogWriter<W> {
    fn on_transition(&mut self, t: &Transition<'_>) {
        if self.error.is_some() {
            return;
        }
        let usec = t.time.saturating_sub(self.origin).as_micros() as u64;
        self.buf.clear();
        encode_transition(&mut self.buf, usec, self.uids[t.node.0 as usize], t.to);
        if let Err(e) = self.out.write_all(&self.buf) {
            self.error = Some(e);
        }
    }
}

/// One status change read from a log.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LoggedTransition {
    /// Microseconds since the log's first timestamp.
    pub usec: u64,
    pub uid: u16,
    pub status: NodeStatus,
}

/// A node of a log's tree, in the order the tree is drawn (subtrees expanded in place).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoggedNode {
    pub uid: u16,
    /// The element's tag: the node's registration ID (`Sequence`, `SubTree`, `Pull`).
    pub id: String,
    /// Its `name` (a SubTree's tree ID).
    pub name: String,
    pub depth: usize,
}

/// A `.btlog` file read back.
#[derive(Clone, Debug)]
pub struct Btlog {
    pub xml: String,
    /// Microseconds since the Unix epoch when the log began.
    pub first_timestamp_usec: i64,
    pub transitions: Vec<LoggedTransition>,
    /// Bytes after the last whole transition (a log cut short while being written).
    pub trailing_bytes: usize,
}

impl Btlog {
    pub fn parse(b: &[u8]) -> Result<Btlog, BtlogError> {
        let head = MAGIC.len();
        if b.len() < head || &b[..head] != MAGIC {
            return Err(BtlogError::BadMagic);
        }
        let truncated = |what| BtlogError::Truncated { len: b.len(), what };
        let version = *b.get(head).ok_or_else(|| truncated("the format version"))?;
        if version != VERSION {
            return Err(BtlogError::Version { version });
        }
        let at = head + 1;
        let len: [u8; 4] = b
            .get(at..at + 4)
            .and_then(|s| s.try_into().ok())
            .ok_or_else(|| truncated("the XML length"))?;
        let len = i32::from_le_bytes(len);
        let start = at + 4;
        let end = usize::try_from(len)
            .ok()
            .and_then(|l| start.checked_add(l))
            .filter(|&e| e <= b.len())
            .ok_or_else(|| truncated("the tree XML"))?;
        let xml = std::str::from_utf8(&b[start..end])
            .map_err(|_| BtlogError::NotUtf8 { start, end })?
            .to_string();
        let ts: [u8; 8] = b
            .get(end..end + 8)
            .and_then(|s| s.try_into().ok())
            .ok_or_else(|| truncated("the first timestamp"))?;
        let body = &b[end + 8..];
        let mut transitions = Vec::with_capacity(body.len() / TRANSITION_LEN);
        for (index, chunk) in body.chunks_exact(TRANSITION_LEN).enumerate() {
            let (usec, uid, code) = decode_transition(chunk.try_into().expect("9 bytes"));
            let status = match decode_status(code) {
                Some((s, None)) => s,
                _ => {
                    return Err(BtlogError::BadStatus {
                        index,
                        offset: end + 8 + index * TRANSITION_LEN,
                        code,
                    });
                }
            };
            transitions.push(LoggedTransition { usec, uid, status });
        }
        Ok(Btlog {
            xml,
            first_timestamp_usec: i64::from_le_bytes(ts),
            transitions,
            trailing_bytes: body.len() % TRANSITION_LEN,
        })
    }

    /// The log's nodes in drawing order: the main tree (the first `<BehaviorTree>`), each
    /// SubTree followed by the instance whose `_fullpath` it names.
    pub fn nodes(&self) -> Result<Vec<LoggedNode>, BtlogError> {
        let doc = roxmltree::Document::parse(&self.xml).map_err(|e| BtlogError::BadXml {
            reason: e.to_string(),
        })?;
        let trees: Vec<roxmltree::Node> = doc
            .root_element()
            .children()
            .filter(|n| n.has_tag_name("BehaviorTree"))
            .collect();
        let mut out = Vec::new();
        if let Some(main) = trees.first() {
            for root in main.children().filter(|n| n.is_element()) {
                walk(root, 0, &trees, &mut out, 0)?;
            }
        }
        Ok(out)
    }
}

fn walk(
    el: roxmltree::Node,
    depth: usize,
    trees: &[roxmltree::Node],
    out: &mut Vec<LoggedNode>,
    nesting: usize,
) -> Result<(), BtlogError> {
    let bad = |reason: String| BtlogError::BadXml { reason };
    if nesting > 256 {
        return Err(bad("subtrees nested more than 256 deep".into()));
    }
    let tag = el.tag_name().name();
    let uid = el
        .attribute("_uid")
        .ok_or_else(|| bad(format!("<{tag}> has no _uid")))?;
    let uid: u16 = uid
        .parse()
        .map_err(|_| bad(format!("<{tag}> has _uid=\"{uid}\", not a number")))?;
    let is_subtree = tag == "SubTree";
    let name = if is_subtree {
        el.attribute("ID")
    } else {
        el.attribute("name")
    };
    out.push(LoggedNode {
        uid,
        id: tag.to_string(),
        name: name.unwrap_or(tag).to_string(),
        depth,
    });
    if is_subtree {
        let path = el.attribute("_fullpath").unwrap_or_default();
        if let Some(t) = trees
            .iter()
            .find(|t| t.attribute("_fullpath") == Some(path))
        {
            for c in t.children().filter(|n| n.is_element()) {
                walk(c, depth + 1, trees, out, nesting + 1)?;
            }
        }
    } else {
        for c in el.children().filter(|n| n.is_element()) {
            walk(c, depth + 1, trees, out, nesting)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, ManualClock, TreeBuilder, TreeFiles};
    use std::sync::{Arc, Mutex};

    /// A `Write` the test can read after the tree owns the writer.
    #[derive(Clone, Default)]
    struct Shared(Arc<Mutex<Vec<u8>>>);
    impl Write for Shared {
        fn write(&mut self, b: &[u8]) -> io::Result<usize> {
            self.0.lock().unwrap().extend_from_slice(b);
            Ok(b.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn a_written_log_reads_back() {
        let xml = r#"<root BTCPP_format="4" main_tree_to_execute="M">
          <BehaviorTree ID="M"><Sequence><Sleep msec="20"/><SubTree ID="S"/></Sequence></BehaviorTree>
          <BehaviorTree ID="S"><AlwaysFailure/></BehaviorTree></root>"#;
        let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
        let clock = Arc::new(ManualClock::new());
        let mut tree = TreeBuilder::new(&Registry::new())
            .clock(clock.clone())
            .build(&files)
            .unwrap();
        let out = Shared::default();
        tree.add_observer(Box::new(
            BtlogWriter::new(out.clone(), &tree, &Registry::new()).unwrap(),
        ));
        assert_eq!(
            tree.tick_while_running(Duration::from_millis(10)),
            NodeStatus::Failure
        );
        let bytes = out.0.lock().unwrap().clone();
        let log = Btlog::parse(&bytes).unwrap();
        assert_eq!(log.trailing_bytes, 0);
        let seq: Vec<(u64, u16, NodeStatus)> = log
            .transitions
            .iter()
            .map(|t| (t.usec, t.uid, t.status))
            .collect();
        use NodeStatus::*;
        assert_eq!(
            &seq[..3],
            &[(0, 1, Running), (0, 2, Running), (20_000, 2, Success)]
        );
        assert!(seq.contains(&(20_000, 4, Failure)));
        let nodes = log.nodes().unwrap();
        let nodes: Vec<(u16, &str, usize)> = nodes
            .iter()
            .map(|n| (n.uid, n.id.as_str(), n.depth))
            .collect();
        assert_eq!(
            nodes,
            vec![
                (1, "Sequence", 0),
                (2, "Sleep", 1),
                (3, "SubTree", 1),
                (4, "AlwaysFailure", 2)
            ]
        );
        // A log cut inside a transition still reads; one cut in its XML does not.
        assert_eq!(
            Btlog::parse(&bytes[..bytes.len() - 4])
                .unwrap()
                .trailing_bytes,
            5
        );
        assert!(matches!(
            Btlog::parse(&bytes[..40]),
            Err(BtlogError::Truncated { .. })
        ));
        assert_eq!(Btlog::parse(b"hello").unwrap_err(), BtlogError::BadMagic);
    }
}
