//! The FMU's resources folder from `fmi2Instantiate`'s `fmuResourceLocation`, a URI
//! (RFC 3986, FMI 2.0 section 2.1.5): `file:///C:/a%20b/resources`, `file:/home/u/resources`
//! or `file://localhost/...`. Percent-escapes are decoded as UTF-8 bytes. Other schemes
//! (`http:`) and undecodable text give `None`: the model then finds no resource files and
//! names the missing file in its error.
use std::path::PathBuf;

/// The local folder a `file:` URI names, if it is one.
pub fn folder_from_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri
        .strip_prefix("file:")
        .or_else(|| uri.strip_prefix("FILE:"))?;
    // Authority: `//` followed by an empty host or `localhost`.
    let path = if let Some(after) = rest.strip_prefix("//") {
        let slash = after.find('/')?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else {
        rest
    };
    let decoded = percent_decode(path)?;
    // `/C:/dir` on Windows is the drive path `C:/dir`.
    let b = decoded.as_bytes();
    let local = if cfg!(windows) && b.len() >= 3 && b[0] == b'/' && b[2] == b':' {
        decoded[1..].to_string()
    } else {
        decoded
    };
    if local.is_empty() {
        return None;
    }
    Some(PathBuf::from(local))
}

/// `%XX` escapes decoded; `None` for a malformed escape or bytes that are not UTF-8.
fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_in_their_forms() {
        let want = PathBuf::from("/tmp/my fmu/resources/");
        assert_eq!(
            folder_from_uri("file:///tmp/my%20fmu/resources/"),
            Some(want.clone())
        );
        assert_eq!(
            folder_from_uri("file://localhost/tmp/my%20fmu/resources/"),
            Some(want.clone())
        );
        assert_eq!(folder_from_uri("file:/tmp/my fmu/resources/"), Some(want));
        assert_eq!(
            folder_from_uri("file:///t/%C3%A4%2Fx"),
            Some(PathBuf::from("/t/\u{e4}/x"))
        );
    }

    #[test]
    fn other_uris_are_none() {
        assert_eq!(folder_from_uri("http://example.org/resources"), None);
        assert_eq!(folder_from_uri("file://otherhost/r"), None);
        assert_eq!(folder_from_uri("file:///bad%zz"), None);
        assert_eq!(folder_from_uri("file:///bad%C3"), None);
        assert_eq!(folder_from_uri("/plain/path"), None);
        assert_eq!(folder_from_uri(""), None);
    }
}
