//! `--shard I/N`: which slice of a sweep one invocation runs — worlds whose index is I modulo
//! N, so every shard gets a mix of the plates and the slices need not be of equal cost. `auto`
//! takes I (and N) from a job array's environment: Slurm's `SLURM_ARRAY_TASK_ID` (less
//! `SLURM_ARRAY_TASK_MIN`, so an array `--array=1-8` works too) and `SLURM_ARRAY_TASK_COUNT`;
//! Kubernetes' Indexed Job sets only `JOB_COMPLETION_INDEX`, so there say `auto/N`.

use serde::{Deserialize, Serialize};

/// One slice of a sweep: index `index` of `count` (0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    /// The whole sweep.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Whether world `i` belongs to this shard.
    pub fn contains(&self, i: u64) -> bool {
        i % self.count == self.index
    }

    /// Parse `I/N`, `auto` or `auto/N`, reading the job array's variables through `env`.
    pub fn parse(text: &str, env: impl Fn(&str) -> Option<String>) -> Result<Shard, String> {
        let number = |what: &str, s: &str| -> Result<u64, String> {
            s.trim()
                .parse::<u64>()
                .map_err(|_| format!("--shard {text}: {what} '{s}' is not a whole number"))
        };
        let (index_text, count_text) = match text.split_once('/') {
            Some((i, n)) => (i.trim(), Some(n)),
            None => (text.trim(), None),
        };
        let var = |name: &str| -> Result<Option<u64>, String> {
            env(name)
                .map(|v| {
                    v.trim()
                        .parse::<u64>()
                        .map_err(|_| format!("--shard auto: {name}='{v}' is not a whole number"))
                })
                .transpose()
        };
        let (index, count) = if index_text == "auto" {
            let count = match count_text {
                Some(n) => Some(number("the shard count", n)?),
                None => var("SLURM_ARRAY_TASK_COUNT")?,
            };
            let index = match (var("SLURM_ARRAY_TASK_ID")?, var("JOB_COMPLETION_INDEX")?) {
                (Some(id), _) => {
                    let min = var("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
                    id.checked_sub(min).ok_or_else(|| {
                        format!("--shard auto: SLURM_ARRAY_TASK_ID {id} is below SLURM_ARRAY_TASK_MIN {min}")
                    })?
                }
                (None, Some(i)) => i,
                (None, None) => {
                    return Err(format!(
                        "--shard {text}: neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set \
                         (give the shard as I/N outside a job array)"
                    ));
                }
            };
            let count = count.ok_or_else(|| {
                format!(
                    "--shard {text}: the shard count is not in the environment \
                     (SLURM_ARRAY_TASK_COUNT is unset): give it as auto/N"
                )
            })?;
            (index, count)
        } else {
            let n = count_text.ok_or_else(|| {
                format!("--shard {text}: expected I/N (e.g. 0/4), auto or auto/N")
            })?;
            (
                number("the shard index", index_text)?,
                number("the shard count", n)?,
            )
        };
        if count == 0 {
            return Err(format!(
                "--shard {text}: the shard count must be at least 1"
            ));
        }
        if index >= count {
            return Err(format!(
                "--shard {text}: index {index} is not below the count {count} (shards are 0 to {})",
                count - 1
            ));
        }
        Ok(Shard { index, count })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn env(vars: &[(&str, &str)]) -> impl Fn(&str) -> Option<String> {
        let vars: Vec<(String, String)> = vars
            .iter()
            .map(|(k, v)| ((*k).to_owned(), (*v).to_owned()))
            .collect();
        move |k| vars.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone())
    }

    #[test]
    fn shards_come_from_the_flag_or_the_job_array() {
        let none = env(&[]);
        assert_eq!(Shard::parse("2/5", &none), Ok(Shard { index: 2, count: 5 }));
        let slurm = env(&[
            ("SLURM_ARRAY_TASK_ID", "4"),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "8"),
        ]);
        assert_eq!(
            Shard::parse("auto", &slurm),
            Ok(Shard { index: 3, count: 8 })
        );
        let k8s = env(&[("JOB_COMPLETION_INDEX", "6")]);
        assert_eq!(
            Shard::parse("auto/10", &k8s),
            Ok(Shard {
                index: 6,
                count: 10
            })
        );
        for (bad, why) in [
            ("5/5", "not below the count"),
            ("1/0", "at least 1"),
            ("x/3", "not a whole number"),
            ("3", "expected I/N"),
        ] {
            let e = Shard::parse(bad, &none).unwrap_err();
            assert!(e.contains(why), "{bad}: {e}");
        }
        assert!(Shard::parse("auto", &k8s).unwrap_err().contains("auto/N"));
        assert!(
            Shard::parse("auto", &none)
                .unwrap_err()
                .contains("JOB_COMPLETION_INDEX")
        );
        let s = Shard { index: 1, count: 3 };
        let mine: Vec<u64> = (0..8).filter(|i| s.contains(*i)).collect();
        assert_eq!(mine, vec![1, 4, 7]);
    }
}
