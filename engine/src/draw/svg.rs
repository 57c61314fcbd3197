//! SVG: a tree laid out top to bottom, each subtree as wide as its widest row (so boxes never
//! overlap), a parent centred over its children's row; trees drawn apart are stacked, a SubTree
//! linked (dashed) to the tree it opens. Nodes are `<g class="node k-KIND">` elements; with
//! uids they carry `id="n<uid>"` so a page can colour them by status (the web monitor does).

use std::fmt::Write;

use super::Drawing;
use crate::models::esc;
use crate::node_kind::NodeKind;

/// How to draw.
#[derive(Clone, Debug, Default)]
pub struct SvgOptions {
    /// Leave out the `<style>` (a page that styles the nodes itself).
    pub no_style: bool,
}

const CHAR_W: f64 = 7.0;
const LINE_H: f64 = 15.0;
const PAD: f64 = 8.0;
const H_GAP: f64 = 14.0;
const V_GAP: f64 = 36.0;
const TITLE_H: f64 = 26.0;

fn kind_class(k: NodeKind) -> &'static str {
    match k {
        NodeKind::Action => "k-action",
        NodeKind::Condition => "k-condition",
        NodeKind::Control => "k-control",
        NodeKind::Decorator => "k-decorator",
        NodeKind::SubTree => "k-subtree",
    }
}

const STYLE: &str = "text{font:12px sans-serif;fill:#1d2430}.title{font-weight:bold;font-size:13px}\
.node rect{stroke:#56627a;stroke-width:1.2;fill:#fff}.k-control rect{fill:#dbe8fb}\
.k-decorator rect{fill:#efe3fa}.k-condition rect{fill:#fff4d6}.k-subtree rect{fill:#e1f3e4}\
.edge{stroke:#8a94a8;fill:none;stroke-width:1.2}.link{stroke:#3c8d4a;stroke-dasharray:5 4}";

struct Layout {
    /// Centre x, top y, width, height per node.
    boxes: Vec<Option<(f64, f64, f64, f64)>>,
    width: f64,
    height: f64,
}

fn size(d: &Drawing, i: usize) -> (f64, f64) {
    let lines = d.nodes[i].label_lines();
    let chars = lines.iter().map(|l| l.chars().count()).max().unwrap_or(1) as f64;
    (
        (chars * CHAR_W + 2.0 * PAD).max(48.0),
        lines.len() as f64 * LINE_H + PAD,
    )
}

fn row_height(d: &Drawing) -> f64 {
    (0..d.nodes.len()).map(|i| size(d, i).1).fold(0.0, f64::max) + V_GAP
}

fn subtree_width(d: &Drawing, i: usize, memo: &mut Vec<Option<f64>>, depth: usize) -> f64 {
    if let Some(w) = memo[i] {
        return w;
    }
    let own = size(d, i).0;
    let kids: f64 = if depth > 512 {
        0.0
    } else {
        d.nodes[i]
            .children
            .iter()
            .map(|&c| subtree_width(d, c, memo, depth + 1))
            .sum::<f64>()
            + H_GAP * d.nodes[i].children.len().saturating_sub(1) as f64
    };
    let w = own.max(kids);
    memo[i] = Some(w);
    w
}

#[allow(clippy::too_many_arguments)]
fn place(
    d: &Drawing,
    i: usize,
    left: f64,
    top: f64,
    row: f64,
    memo: &mut Vec<Option<f64>>,
    l: &mut Layout,
    depth: usize,
) {
    if l.boxes[i].is_some() || depth > 512 {
        return;
    }
    let sw = subtree_width(d, i, memo, depth);
    let (w, h) = size(d, i);
    l.boxes[i] = Some((left + sw / 2.0, top, w, h));
    l.height = l.height.max(top + h);
    l.width = l.width.max(left + sw);
    let kids = &d.nodes[i].children;
    let total: f64 = kids
        .iter()
        .map(|&c| subtree_width(d, c, memo, depth + 1))
        .sum::<f64>()
        + H_GAP * kids.len().saturating_sub(1) as f64;
    let mut x = left + (sw - total) / 2.0;
    for &c in kids {
        let cw = subtree_width(d, c, memo, depth + 1);
        place(d, c, x, top + row, row, memo, l, depth + 1);
        x += cw + H_GAP;
    }
}

/// The drawing as a standalone SVG document.
pub fn to_svg(d: &Drawing, opts: &SvgOptions) -> String {
    let row = row_height(d);
    let mut memo = vec![None; d.nodes.len()];
    let mut l = Layout {
        boxes: vec![None; d.nodes.len()],
        width: 0.0,
        height: 0.0,
    };
    let mut titles = Vec::new();
    let mut top = 4.0;
    for (tree_id, root) in &d.trees {
        titles.push((tree_id.clone(), top + 14.0));
        place(d, *root, 8.0, top + TITLE_H, row, &mut memo, &mut l, 0);
        top = l.height + V_GAP;
    }
    let (w, h) = (l.width + 16.0, l.height + 12.0);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"bt-drawing\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\">\n"
    );
    if !opts.no_style {
        let _ = writeln!(out, "<style>{STYLE}</style>");
    }
    for (t, y) in &titles {
        let _ = writeln!(
            out,
            "<text class=\"title\" x=\"8\" y=\"{y:.1}\">{}</text>",
            esc(t)
        );
    }
    for (i, n) in d.nodes.iter().enumerate() {
        let Some((cx, y, _, bh)) = l.boxes[i] else {
            continue;
        };
        for &c in &n.children {
            if let Some((ccx, cy, _, _)) = l.boxes[c] {
                let (y0, y1) = (y + bh, cy);
                let ym = (y0 + y1) / 2.0;
                let _ = writeln!(
                    out,
                    "<path class=\"edge\" d=\"M{cx:.1},{y0:.1} C{cx:.1},{ym:.1} {ccx:.1},{ym:.1} {ccx:.1},{y1:.1}\"/>"
                );
            }
        }
    }
    for (from, to) in &d.links {
        if let (Some((x0, y0, w0, h0)), Some((x1, y1, _, _))) = (l.boxes[*from], l.boxes[*to]) {
            let (sx, sy) = (x0 + w0 / 2.0, y0 + h0 / 2.0);
            let _ = writeln!(
                out,
                "<path class=\"edge link\" d=\"M{sx:.1},{sy:.1} C{:.1},{sy:.1} {x1:.1},{:.1} {x1:.1},{y1:.1}\"/>",
                sx + 60.0,
                y1 - 40.0
            );
        }
    }
    for (i, n) in d.nodes.iter().enumerate() {
        let Some((cx, y, bw, bh)) = l.boxes[i] else {
            continue;
        };
        let id = n
            .uid
            .map(|u| format!(" id=\"n{u}\" data-uid=\"{u}\""))
            .unwrap_or_default();
        let _ = writeln!(out, "<g class=\"node {}\"{id}>", kind_class(n.kind));
        let rx = if n.kind == NodeKind::Control { 9 } else { 3 };
        let _ = writeln!(
            out,
            "<rect x=\"{:.1}\" y=\"{y:.1}\" width=\"{bw:.1}\" height=\"{bh:.1}\" rx=\"{rx}\"/>",
            cx - bw / 2.0
        );
        for (k, line) in n.label_lines().iter().enumerate() {
            let ty = y + PAD / 2.0 + LINE_H * (k as f64 + 0.8);
            let weight = if k == 0 && n.name.is_some() {
                " font-weight=\"bold\""
            } else {
                ""
            };
            let _ = writeln!(
                out,
                "<text x=\"{cx:.1}\" y=\"{ty:.1}\" text-anchor=\"middle\"{weight}>{}</text>",
                esc(line)
            );
        }
        out.push_str("</g>\n");
    }
    out.push_str("</svg>\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::draw::DrawNode;

    fn leaf(id: &str) -> DrawNode {
        DrawNode {
            id: id.into(),
            name: None,
            kind: NodeKind::Action,
            children: vec![],
            uid: None,
            subtree: None,
        }
    }

    #[test]
    fn boxes_do_not_overlap_and_parents_sit_over_children() {
        let mut root = leaf("Sequence");
        root.kind = NodeKind::Control;
        root.children = vec![1, 2, 3];
        root.uid = Some(1);
        let d = Drawing {
            nodes: vec![root, leaf("AVeryLongActionName"), leaf("B"), leaf("C")],
            trees: vec![("T".into(), 0)],
            links: vec![],
        };
        let svg = to_svg(&d, &SvgOptions::default());
        assert!(roxmltree::Document::parse(&svg).is_ok(), "{svg}");
        assert!(svg.contains("id=\"n1\""));
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let rects: Vec<(f64, f64, f64)> = doc
            .descendants()
            .filter(|n| n.has_tag_name("rect"))
            .map(|r| {
                let f = |a| r.attribute(a).unwrap().parse::<f64>().unwrap();
                (f("x"), f("y"), f("width"))
            })
            .collect();
        let kids = &rects[1..];
        for w in kids.windows(2) {
            assert!(w[0].0 + w[0].2 <= w[1].0, "overlap: {kids:?}");
            assert_eq!(w[0].1, w[1].1);
        }
        let centre = |r: &(f64, f64, f64)| r.0 + r.2 / 2.0;
        let block = (kids[0].0 + kids[2].0 + kids[2].2) / 2.0;
        assert!((centre(&rects[0]) - block).abs() < 1.0);
        assert!(rects[0].1 < kids[0].1);
    }
}
