//! The attributes of an element, the one thing the element functions (`elements.rs`) read, and
//! the typed readers over them that several elements share.

use std::borrow::Cow;
use std::path::Path;

use quick_xml::events::attributes::Attributes;
use quick_xml::events::BytesStart;

use super::malformed;
use crate::error::Result;

/// An element's attributes in document order, borrowed from the document where a value holds
/// no escapes. An element has a handful, so a list searched from the end costs less than
/// hashing every name, and borrowing spares two allocations per attribute (together a fifth of
/// reading a large description); the last of equal names wins, as an insert into a map would.
#[derive(Clone, Debug, Default)]
pub(super) struct Attrs<'x>(Vec<(Cow<'x, str>, Cow<'x, str>)>);

impl<'x> Attrs<'x> {
    pub(super) fn get(&self, key: &str) -> Option<&str> {
        self.0
            .iter()
            .rev()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_ref())
    }
    /// The value of `key`, copied out of the document.
    pub(super) fn owned(&self, key: &str) -> Option<String> {
        self.get(key).map(str::to_owned)
    }
    /// The value of `key` read as a `T` after trimming; `None` when absent or not a `T`.
    pub(super) fn parsed<T: std::str::FromStr>(&self, key: &str) -> Option<T> {
        self.get(key).and_then(|s| s.trim().parse().ok())
    }
    /// Attributes written out, for tests of the element functions.
    #[cfg(test)]
    pub(super) fn of(pairs: &[(&'x str, &'x str)]) -> Self {
        Attrs(
            pairs
                .iter()
                .map(|&(k, v)| (Cow::Borrowed(k), Cow::Borrowed(v)))
                .collect(),
        )
    }
    /// Both attribute sets in one, `other`'s winning where a name is in both.
    pub(super) fn extend(&mut self, other: Attrs<'x>) {
        self.0.extend(other.0);
    }
}

/// The attributes of `e`, an element of `doc`: borrowed from `doc` where `e` lies in it (a
/// reader over a string hands out such elements), else copied out of `e`.
pub(super) fn attrs_of<'x>(doc: &'x str, e: &BytesStart<'_>, path: &Path) -> Result<Attrs<'x>> {
    let name_len = e.name().as_ref().len();
    let raw: &[u8] = e;
    let offset = (raw.as_ptr() as usize).wrapping_sub(doc.as_ptr() as usize);
    let inside = offset
        .checked_add(raw.len())
        .is_some_and(|end| end <= doc.len());
    if let Some(text) = inside
        .then(|| doc.get(offset..offset + raw.len()))
        .flatten()
    {
        return collect_attrs(Attributes::new(text, name_len), path);
    }
    let text =
        std::str::from_utf8(raw).map_err(|_| malformed(path, "an element's text is not UTF-8"))?;
    let a = collect_attrs(Attributes::new(text, name_len), path)?;
    Ok(Attrs(
        a.0.into_iter()
            .map(|(k, v)| (Cow::Owned(k.into_owned()), Cow::Owned(v.into_owned())))
            .collect(),
    ))
}

fn collect_attrs<'x>(attributes: Attributes<'x>, path: &Path) -> Result<Attrs<'x>> {
    let mut out = Attrs(Vec::with_capacity(8));
    for a in attributes {
        let a = a.map_err(|err| malformed(path, format!("bad attribute: {err}")))?;
        let k = a.key.local_name().into_inner();
        let key = std::str::from_utf8(k)
            .map(Cow::Borrowed)
            .unwrap_or_else(|_| Cow::Owned(String::from_utf8_lossy(k).into_owned()));
        let value = a
            .unescape_value()
            .map_err(|err| malformed(path, format!("bad attribute value: {err}")))?;
        out.0.push((key, value));
    }
    Ok(out)
}

/// A boolean attribute: absent is false.
pub(super) fn flag(a: &Attrs, key: &str) -> bool {
    matches!(a.get(key), Some("true") | Some("1"))
}

/// A floating-point attribute: absent is `None`, anything but a number an error.
pub(super) fn float_attr(a: &Attrs, key: &str, path: &Path) -> Result<Option<f64>> {
    match a.get(key) {
        None => Ok(None),
        Some(s) => s
            .trim()
            .parse::<f64>()
            .map(Some)
            .map_err(|_| malformed(path, format!("attribute {key}=\"{s}\" is not a number"))),
    }
}
