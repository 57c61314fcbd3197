//! Point-cloud sources for DetectRope/DetectPlate: a directory of PLY/PCD frames or a TCP
//! stream, turned into world points by the robot file's calibration (world ← camera).

pub mod pcd;
pub mod ply;
pub mod stream;

use std::path::{Path, PathBuf};
use std::time::Duration;

use nalgebra::{Matrix4, Point3};

use crate::error::Ur3eError;
use crate::robot_file::{CameraConfig, CloudSourceConfig};

/// The largest frame file read (bytes): a 640 × 480 cloud of 16-byte points is 5 MB.
pub const MAX_FRAME_BYTES: u64 = 256 << 20;

/// The size of frame file `path`, if it may be read: a regular file (a FIFO would block the
/// run, a device never end) of at most [`MAX_FRAME_BYTES`].
fn frame_size(path: &Path) -> Result<u64, String> {
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    if !meta.is_file() {
        return Err("cannot read: not a regular file".into());
    }
    if meta.len() > MAX_FRAME_BYTES {
        return Err(format!(
            "{} bytes is larger than the {MAX_FRAME_BYTES} bytes a frame may have",
            meta.len()
        ));
    }
    Ok(meta.len())
}

/// Read one frame file by its extension.
pub fn read_file(path: &Path) -> Result<Vec<Point3<f64>>, Ur3eError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let r = match ext.as_str() {
        "ply" => ply::read(path),
        "pcd" => pcd::read(path),
        other => Err(format!(
            "unknown point-cloud file type '.{other}' (expected .ply or .pcd)"
        )),
    };
    r.map_err(|reason| Ur3eError::Cloud {
        source_name: path.display().to_string(),
        reason,
    })
}

enum Source {
    /// Frames in name order; the last one is repeated once all have been read.
    Dir {
        files: Vec<PathBuf>,
        next: usize,
    },
    Stream(stream::StreamSource),
}

/// The scene camera: a source and its calibration.
pub struct Camera {
    source: Source,
    scale_to_m: f64,
    world_from_camera: Matrix4<f64>,
}

impl Camera {
    pub fn open(config: &CameraConfig) -> Result<Camera, Ur3eError> {
        let source = match &config.source {
            CloudSourceConfig::Dir(dir) => {
                let err = |reason: String| Ur3eError::Cloud {
                    source_name: dir.display().to_string(),
                    reason,
                };
                let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
                    .map_err(|e| err(format!("cannot list frames: {e}")))?
                    .filter_map(|e| e.ok().map(|e| e.path()))
                    .filter(|p| {
                        matches!(
                            p.extension()
                                .and_then(|e| e.to_str())
                                .map(str::to_ascii_lowercase)
                                .as_deref(),
                            Some("ply" | "pcd")
                        )
                    })
                    .collect();
                files.sort();
                if files.is_empty() {
                    return Err(err("no .ply or .pcd frames in this directory".into()));
                }
                Source::Dir { files, next: 0 }
            }
            CloudSourceConfig::Tcp(addr) => Source::Stream(stream::StreamSource::start(
                *addr,
                Duration::from_millis(500),
            )),
        };
        Ok(Camera {
            source,
            scale_to_m: config.scale_to_m,
            world_from_camera: config.world_from_camera,
        })
    }

    pub fn name(&self) -> String {
        match &self.source {
            Source::Dir { files, next } => {
                let i = next.saturating_sub(1).min(files.len() - 1);
                files[i].display().to_string()
            }
            Source::Stream(s) => s.name(),
        }
    }

    /// The next frame in the world frame (m).
    pub fn frame(&mut self) -> Result<Vec<Point3<f64>>, Ur3eError> {
        let raw = match &mut self.source {
            Source::Dir { files, next } => {
                let i = (*next).min(files.len() - 1);
                *next += 1;
                read_file(&files[i])?
            }
            Source::Stream(s) => s.latest().map_err(|reason| Ur3eError::Cloud {
                source_name: s.name(),
                reason,
            })?,
        };
        Ok(raw
            .into_iter()
            .map(|p| {
                let p = self.world_from_camera * (p.coords * self.scale_to_m).push(1.0);
                Point3::new(p.x, p.y, p.z)
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(dir: &Path) -> CameraConfig {
        let mut m = Matrix4::identity();
        m[(2, 3)] = 2.0; // camera 2 m above the world origin
        m[(1, 1)] = -1.0;
        m[(2, 2)] = -1.0; // looking down
        CameraConfig {
            source: CloudSourceConfig::Dir(dir.to_owned()),
            scale_to_m: 0.001,
            world_from_camera: m,
        }
    }

    #[test]
    fn directory_frames_in_order_into_the_world() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("000.ply"),
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n100 200 500\n",
        )
        .unwrap();
        let mut bin = b"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n".to_vec();
        for v in [0f32, 0.0, 1000.0] {
            bin.extend_from_slice(&v.to_le_bytes());
        }
        std::fs::write(dir.path().join("001.ply"), bin).unwrap();
        std::fs::write(dir.path().join("notes.txt"), "not a frame").unwrap();
        let mut cam = Camera::open(&config(dir.path())).unwrap();
        let a = cam.frame().unwrap();
        assert!(
            (a[0] - Point3::new(0.1, -0.2, 1.5)).norm() < 1e-9,
            "{:?}",
            a[0]
        );
        let b = cam.frame().unwrap();
        assert!(
            (b[0] - Point3::new(0.0, 0.0, 1.0)).norm() < 1e-9,
            "{:?}",
            b[0]
        );
        // Past the last frame the last one repeats.
        assert_eq!(cam.frame().unwrap(), b);
        std::fs::write(
            dir.path().join("002.ply"),
            "ply\nformat ascii 1.0\nelement face 0\nend_header\n",
        )
        .unwrap();
        let mut cam = Camera::open(&config(dir.path())).unwrap();
        cam.frame().unwrap();
        cam.frame().unwrap();
        let e = cam.frame().unwrap_err().to_string();
        assert!(e.contains("002.ply") && e.contains("vertex"), "{e}");
    }
}
