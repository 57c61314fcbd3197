//! PCD frames (Point Cloud Library format v0.7), `DATA ascii` and `DATA binary`.
//!
//! Parsed by hand: the pcd-rs crate declares no licence, and only the header and the x/y/z
//! fields matter here. Header lines after PCL's "The PCD (Point Cloud Data) file format":
//! `VERSION`, `FIELDS`, `SIZE`, `TYPE` (I, U, F), `COUNT`, `WIDTH`, `HEIGHT`, `VIEWPOINT`,
//! `POINTS`, `DATA`. `binary_compressed` is refused with a clear message.

use std::path::Path;

use nalgebra::Point3;

struct Field {
    name: String,
    size: usize,
    kind: char,
    count: usize,
}

fn value(bytes: &[u8], kind: char) -> Option<f64> {
    Some(match (kind, bytes.len()) {
        ('F', 4) => f32::from_le_bytes(bytes.try_into().ok()?) as f64,
        ('F', 8) => f64::from_le_bytes(bytes.try_into().ok()?),
        ('I', 1) => bytes[0] as i8 as f64,
        ('U', 1) => bytes[0] as f64,
        ('I', 2) => i16::from_le_bytes(bytes.try_into().ok()?) as f64,
        ('U', 2) => u16::from_le_bytes(bytes.try_into().ok()?) as f64,
        ('I', 4) => i32::from_le_bytes(bytes.try_into().ok()?) as f64,
        ('U', 4) => u32::from_le_bytes(bytes.try_into().ok()?) as f64,
        _ => return None,
    })
}

/// The points of a PCD file, in the file's frame and unit.
pub fn read(path: &Path) -> Result<Vec<Point3<f64>>, String> {
    let size = super::frame_size(path)?;
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| std::io::Read::read_to_end(&mut std::io::Read::take(f, size), &mut bytes))
        .map_err(|e| format!("cannot read: {e}"))?;
    parse(&bytes)
}

pub fn parse(bytes: &[u8]) -> Result<Vec<Point3<f64>>, String> {
    let mut at = 0;
    let mut line_no = 0;
    let mut fields: Vec<Field> = Vec::new();
    let (mut sizes, mut types, mut counts) = (Vec::new(), Vec::new(), Vec::new());
    let mut points: Option<usize> = None;
    let data;
    loop {
        let Some(end) = bytes[at..].iter().position(|b| *b == b'\n') else {
            return Err("header ends before its DATA line".into());
        };
        let line = String::from_utf8_lossy(&bytes[at..at + end])
            .trim()
            .to_owned();
        at += end + 1;
        line_no += 1;
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut words = line.split_whitespace();
        let key = words.next().unwrap_or("");
        let rest: Vec<&str> = words.collect();
        let bad = |what: &str| format!("line {line_no}: bad {what} '{line}'");
        match key {
            "VERSION" | "WIDTH" | "HEIGHT" | "VIEWPOINT" => {}
            "FIELDS" => {
                fields = rest
                    .iter()
                    .map(|n| Field {
                        name: n.to_string(),
                        size: 4,
                        kind: 'F',
                        count: 1,
                    })
                    .collect()
            }
            "SIZE" => {
                sizes = rest
                    .iter()
                    .map(|s| s.parse::<usize>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| bad("SIZE"))?
            }
            "TYPE" => {
                types = rest
                    .iter()
                    .map(|s| s.chars().next().unwrap_or('?'))
                    .collect()
            }
            "COUNT" => {
                counts = rest
                    .iter()
                    .map(|s| s.parse::<usize>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| bad("COUNT"))?
            }
            "POINTS" => {
                points = Some(
                    rest.first()
                        .and_then(|s| s.parse().ok())
                        .ok_or_else(|| bad("POINTS"))?,
                )
            }
            "DATA" => {
                data = rest
                    .first()
                    .map(|s| s.to_string())
                    .ok_or_else(|| bad("DATA"))?;
                break;
            }
            other => return Err(format!("line {line_no}: unknown header key '{other}'")),
        }
    }
    if fields.is_empty() {
        return Err("no FIELDS line".into());
    }
    for (i, f) in fields.iter_mut().enumerate() {
        f.size = *sizes.get(i).unwrap_or(&4);
        f.kind = *types.get(i).unwrap_or(&'F');
        f.count = *counts.get(i).unwrap_or(&1);
    }
    let index = |n: &str| {
        fields.iter().position(|f| f.name == n).ok_or_else(|| {
            format!(
                "no '{n}' field (FIELDS has {})",
                fields
                    .iter()
                    .map(|f| f.name.as_str())
                    .collect::<Vec<_>>()
                    .join(" ")
            )
        })
    };
    let (ix, iy, iz) = (index("x")?, index("y")?, index("z")?);
    let n = points.ok_or("no POINTS line")?;
    // POINTS is the header's word: reserve only what the bytes could hold.
    let mut out = Vec::with_capacity(n.min(bytes.len() - at));
    let mut push = |p: Point3<f64>| {
        if p.iter().all(|c| c.is_finite()) {
            out.push(p);
        }
    };
    match data.as_str() {
        "ascii" => {
            let text = String::from_utf8_lossy(&bytes[at..]);
            // Columns: each field takes COUNT columns.
            let col = |i: usize| fields[..i].iter().map(|f| f.count).sum::<usize>();
            let (cx, cy, cz) = (col(ix), col(iy), col(iz));
            for (k, line) in text
                .lines()
                .filter(|l| !l.trim().is_empty())
                .take(n)
                .enumerate()
            {
                let cols: Vec<&str> = line.split_whitespace().collect();
                let get = |c: usize| -> Result<f64, String> {
                    let s = cols
                        .get(c)
                        .ok_or_else(|| format!("point {k}: too few columns"))?;
                    // PCL writes missing values as "nan".
                    s.parse::<f64>()
                        .map_err(|_| format!("point {k}: '{s}' is not a number"))
                };
                push(Point3::new(get(cx)?, get(cy)?, get(cz)?));
            }
        }
        "binary" => {
            // SIZE, COUNT and POINTS are the header's words: checked, so a huge one is a
            // message rather than an overflow.
            let stride = fields
                .iter()
                .try_fold(0usize, |s, f| s.checked_add(f.size.checked_mul(f.count)?))
                .ok_or("SIZE × COUNT is too large")?;
            let offset = |i: usize| fields[..i].iter().map(|f| f.size * f.count).sum::<usize>();
            let body = &bytes[at..];
            let need = stride.checked_mul(n);
            if need.is_none_or(|need| body.len() < need) {
                let need = need.map_or("more than memory can hold".into(), |x| x.to_string());
                return Err(format!(
                    "binary data holds {} bytes, {n} points of {stride} bytes need {need}",
                    body.len(),
                ));
            }
            for k in 0..n {
                let rec = &body[k * stride..(k + 1) * stride];
                let get = |i: usize| {
                    let o = offset(i);
                    value(&rec[o..o + fields[i].size], fields[i].kind).ok_or_else(|| {
                        format!(
                            "field '{}' has an unsupported type {}{}",
                            fields[i].name, fields[i].kind, fields[i].size
                        )
                    })
                };
                push(Point3::new(get(ix)?, get(iy)?, get(iz)?));
            }
        }
        other => return Err(format!("DATA {other} is not supported (ascii or binary)")),
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_header_counts_are_messages() {
        // A header's POINTS or SIZE once went straight into an allocation or a multiplication.
        let head = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
        for (points, data) in [
            (usize::MAX, "ascii"),
            (usize::MAX, "binary"),
            (1 << 40, "binary"),
        ] {
            let text = format!("{head}POINTS {points}\nDATA {data}\n0 0 0\n");
            let r = parse(text.as_bytes());
            assert!(
                r.is_err() || r.as_ref().is_ok_and(|p| p.len() == 1),
                "{r:?}"
            );
        }
        let text = format!(
            "FIELDS x y z\nSIZE {} 4 4\nCOUNT 2 1 1\nPOINTS 1\nDATA binary\n",
            usize::MAX
        );
        assert!(parse(text.as_bytes()).unwrap_err().contains("too large"));
    }

    #[test]
    fn ascii_and_binary_agree() {
        let ascii = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0.1 0.2 0.3 0\nnan nan nan 0\n";
        assert_eq!(
            parse(ascii.as_bytes()).unwrap(),
            vec![Point3::new(0.1f64, 0.2, 0.3)]
        );
        let mut bin = b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary\n".to_vec();
        for v in [1.5f32, -2.0, 0.25] {
            bin.extend_from_slice(&v.to_le_bytes());
        }
        assert_eq!(parse(&bin).unwrap(), vec![Point3::new(1.5, -2.0, 0.25)]);
        assert!(parse(&bin[..bin.len() - 2]).unwrap_err().contains("need"));
        let e = parse(b"VERSION 0.7\nFIELDS x y\nPOINTS 0\nDATA ascii\n").unwrap_err();
        assert!(e.contains("no 'z' field"), "{e}");
    }
}
