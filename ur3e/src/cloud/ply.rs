//! PLY frames (ascii and binary_little_endian/big_endian), read with the ply-rs-bw crate: the
//! `x`, `y`, `z` properties of the `vertex` element.

use std::io::{BufReader, Read};
use std::path::Path;

use nalgebra::Point3;
use ply_rs_bw::parser::{Parser, Reader};
use ply_rs_bw::ply::{DefaultElement, Encoding, Property, PropertyType, ScalarType};

fn scalar(p: &Property) -> Option<f64> {
    Some(match p {
        Property::Float(v) => *v as f64,
        Property::Double(v) => *v,
        Property::Char(v) => *v as f64,
        Property::UChar(v) => *v as f64,
        Property::Short(v) => *v as f64,
        Property::UShort(v) => *v as f64,
        Property::Int(v) => *v as f64,
        Property::UInt(v) => *v as f64,
        _ => return None,
    })
}

/// The most items of one element read (as many points as a streamed frame may have).
pub const MAX_ITEMS: u64 = super::stream::MAX_POINTS as u64;

fn scalar_bytes(t: &ScalarType) -> u64 {
    match t {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

/// The vertices of a PLY file, in the file's frame and unit.
pub fn read(path: &Path) -> Result<Vec<Point3<f64>>, String> {
    let size = super::frame_size(path)?;
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open: {e}"))?;
    read_from(file.take(size), size)
}

/// The vertices of PLY bytes from `source`, `size` bytes long. The header is checked before
/// the payload is read: the parser reserves what the header's counts say (an element count)
/// or what each list's length says, so a count larger than the bytes could hold, or a list
/// with a 32-bit length, is refused rather than allocated.
pub fn read_from(source: impl Read, size: u64) -> Result<Vec<Point3<f64>>, String> {
    let parser = Parser::<DefaultElement>::new();
    let mut reader = Reader::new(BufReader::new(source));
    let bad = |e: ply_rs_bw::parser::ParseError| format!("not a readable PLY file: {e}");
    let header = parser.read_header(&mut reader).map_err(bad)?;
    let ascii = header.encoding == Encoding::Ascii;
    for (name, e) in &header.elements {
        // The fewest bytes one item takes: a number and a space each in ASCII, else each
        // scalar's size (a list's length for a list).
        let mut least = 0u64;
        for (p, def) in &e.properties {
            least += match &def.data_type {
                _ if ascii => 2,
                PropertyType::Scalar(t) => scalar_bytes(t),
                PropertyType::List(ScalarType::Int | ScalarType::UInt, _) => {
                    return Err(format!(
                        "property '{p}' of '{name}' is a list with a 32-bit length (8 or 16 bits are read)"
                    ));
                }
                PropertyType::List(t, _) => scalar_bytes(t),
            };
        }
        let count = e.count as u64;
        if count > MAX_ITEMS || count.saturating_mul(least.max(1)) > size {
            return Err(format!(
                "the header's element '{name}' has {count} items, more than the file's {size} bytes can hold (at most {MAX_ITEMS})"
            ));
        }
    }
    let payload = parser.read_payload(&mut reader, &header).map_err(bad)?;
    let vertices = payload
        .get("vertex")
        .ok_or("no 'vertex' element in the PLY header")?;
    let mut out = Vec::with_capacity(vertices.len());
    for (i, v) in vertices.iter().enumerate() {
        let coord = |k: &str| {
            v.get(k)
                .and_then(scalar)
                .ok_or_else(|| format!("vertex {i} has no numeric '{k}' property"))
        };
        let p = Point3::new(coord("x")?, coord("y")?, coord("z")?);
        // Depth cameras mark missing pixels with NaN: they are no points.
        if p.iter().all(|c| c.is_finite()) {
            out.push(p);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read_text(text: &str) -> Result<Vec<Point3<f64>>, String> {
        read_from(text.as_bytes(), text.len() as u64)
    }

    #[test]
    fn vertices_are_read() {
        let text = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 1 2\n3 4 5\n";
        let p = read_text(text).unwrap();
        assert_eq!(p, [Point3::new(0.0, 1.0, 2.0), Point3::new(3.0, 4.0, 5.0)]);
    }

    #[test]
    fn counts_the_bytes_cannot_hold_are_refused_before_reading() {
        // The parser reserves an element's count and each list's length as given: a header
        // saying 10^15 vertices, or a 32-bit list length, once went straight into allocations.
        let huge = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
        let err = read_text(huge).unwrap_err();
        assert!(err.contains("more than the file's"), "{err}");
        let list = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty list uint float x\nend_header\n\u{ff}\u{ff}";
        let err = read_text(list).unwrap_err();
        assert!(err.contains("32-bit length"), "{err}");
    }
}
