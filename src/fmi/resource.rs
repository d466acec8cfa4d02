//! Decoding of the `fmuResourceLocation` URI passed to fmi2Instantiate into a file system path.

use std::path::PathBuf;

/// The path of a `file:` URI: `file:/p`, `file:///p`, `file://localhost/p`, with `%XX` escapes
/// decoded (as UTF-8 bytes). Raw spaces are accepted, as some importers send them unescaped.
pub fn decode_file_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location \"{uri}\" is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // Authority: empty or localhost only.
        let slash = after.find('/').unwrap_or(after.len());
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location \"{uri}\" names a remote host \"{host}\""
            ));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location \"{uri}\" has no absolute path"));
    }
    let bytes = percent_decode(path).ok_or_else(|| format!("bad %-escape in \"{uri}\""))?;
    let s = String::from_utf8(bytes).map_err(|_| format!("\"{uri}\" is not UTF-8"))?;
    Ok(PathBuf::from(s))
}

fn percent_decode(s: &str) -> Option<Vec<u8>> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3)?;
            let hex = std::str::from_utf8(hex).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(uri: &str) -> String {
        decode_file_uri(uri).unwrap().to_string_lossy().into_owned()
    }

    #[test]
    fn decodes_the_usual_forms() {
        assert_eq!(ok("file:///tmp/fmu/resources"), "/tmp/fmu/resources");
        assert_eq!(ok("file:/tmp/fmu/resources/"), "/tmp/fmu/resources/");
        assert_eq!(ok("file://localhost/tmp/r"), "/tmp/r");
        assert_eq!(ok("file://LOCALHOST/tmp/r"), "/tmp/r");
        assert_eq!(ok("file:///tmp/my%20dir/r%C3%A9s"), "/tmp/my dir/rés");
        assert_eq!(ok("file:///tmp/my dir/res"), "/tmp/my dir/res");
        assert_eq!(ok("file:///a%2fb"), "/a/b");
    }

    #[test]
    fn rejects_the_rest() {
        assert!(decode_file_uri("http://x/y").is_err());
        assert!(decode_file_uri("file://server/share").is_err());
        assert!(decode_file_uri("file:relative/path").is_err());
        assert!(decode_file_uri("file:///bad%2").is_err());
        assert!(decode_file_uri("file:///bad%zz").is_err());
        assert!(decode_file_uri("file:///bad%ff").is_err());
        assert!(decode_file_uri("/tmp/plain").is_err());
    }
}
