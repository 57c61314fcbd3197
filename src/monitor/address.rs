//! `[HOST:]PORT` as the `--groot` and `--monitor` flags take it.

use std::fmt;
use std::str::FromStr;

/// Where a server listens. Without a host, loopback: nothing is exposed unless asked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HostPort {
    pub host: String,
    /// 0 picks a free port (the server says which).
    pub port: u16,
}

impl FromStr for HostPort {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let (host, port) = match s.rsplit_once(':') {
            Some((h, p)) => (h.trim_start_matches('[').trim_end_matches(']'), p),
            None => ("127.0.0.1", s),
        };
        if host.is_empty() {
            return Err(format!("\"{s}\": the host before ':' is empty"));
        }
        let port = port
            .parse::<u16>()
            .map_err(|_| format!("\"{s}\": the port must be a number 0..65535, not \"{port}\""))?;
        Ok(HostPort {
            host: host.to_string(),
            port,
        })
    }
}

impl fmt::Display for HostPort {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.host.contains(':') {
            write!(f, "[{}]:{}", self.host, self.port)
        } else {
            write!(f, "{}:{}", self.host, self.port)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn host_is_optional_and_ports_are_checked() {
        assert_eq!(
            "1667".parse::<HostPort>().unwrap(),
            HostPort {
                host: "127.0.0.1".into(),
                port: 1667
            }
        );
        assert_eq!("0.0.0.0:80".parse::<HostPort>().unwrap().host, "0.0.0.0");
        assert_eq!("[::1]:9".parse::<HostPort>().unwrap().host, "::1");
        assert!(
            "localhost:99999"
                .parse::<HostPort>()
                .unwrap_err()
                .contains("0..65535")
        );
        assert!(":5".parse::<HostPort>().is_err());
        assert!("x".parse::<HostPort>().is_err());
    }
}
