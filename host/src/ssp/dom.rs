//! A small element tree of an XML document, read with quick-xml's namespace-aware reader: each
//! element keeps its local name, its namespace (resolved from the prefixes the file declares,
//! whatever they are), its attributes (local names, unescaped) and its text. Enough for the
//! SSP files, which carry their data in attributes and nested elements.

use quick_xml::events::Event;
use quick_xml::name::ResolveResult;
use quick_xml::NsReader;

/// One element.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Element {
    /// Local name (`Component` of `ssd:Component`).
    pub name: String,
    /// The namespace URI, if bound.
    pub namespace: Option<String>,
    /// Attributes in document order: (local name, value).
    pub attributes: Vec<(String, String)>,
    /// Child elements in document order.
    pub children: Vec<Element>,
    /// Text and CDATA content, concatenated.
    pub text: String,
    /// The 1-based line the element starts on.
    pub line: usize,
}

impl Element {
    /// An attribute's value.
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
    }

    /// The child elements of a local name.
    pub fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// The first child element of a local name.
    pub fn child(&self, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.name == name)
    }
}

/// Parses a document into its root element; `Err` is the parser's message with the line.
pub fn parse(text: &str) -> Result<Element, String> {
    let mut reader = NsReader::from_str(text);
    let mut stack: Vec<Element> = Vec::new();
    let mut root: Option<Element> = None;
    let line_at = |pos: u64| text[..(pos as usize).min(text.len())].matches('\n').count() + 1;
    loop {
        let pos = reader.buffer_position();
        let (resolved, event) = match reader.read_resolved_event() {
            Ok(x) => x,
            Err(e) => return Err(format!("line {}: not well-formed XML: {e}", line_at(reader.error_position()))),
        };
        let namespace = match resolved {
            ResolveResult::Bound(ns) => Some(String::from_utf8_lossy(ns.as_ref()).into_owned()),
            ResolveResult::Unbound => None,
            ResolveResult::Unknown(p) => {
                return Err(format!(
                    "line {}: the prefix '{}' is not bound to a namespace",
                    line_at(pos),
                    String::from_utf8_lossy(&p)
                ))
            }
        };
        match event {
            Event::Start(_) | Event::Empty(_) if root.is_some() => {
                return Err(format!("line {}: content after the root element", line_at(pos)));
            }
            Event::Start(ref e) | Event::Empty(ref e) => {
                let mut el = Element {
                    name: String::from_utf8_lossy(e.local_name().as_ref()).into_owned(),
                    namespace,
                    line: line_at(pos),
                    ..Element::default()
                };
                for a in e.attributes() {
                    let a = a.map_err(|err| format!("line {}: bad attribute: {err}", el.line))?;
                    if a.key.as_namespace_binding().is_some() {
                        continue;
                    }
                    let value = a
                        .unescape_value()
                        .map_err(|err| format!("line {}: bad attribute value: {err}", el.line))?
                        .into_owned();
                    el.attributes.push((String::from_utf8_lossy(a.key.local_name().as_ref()).into_owned(), value));
                }
                if matches!(event, Event::Start(_)) {
                    stack.push(el);
                } else {
                    match stack.last_mut() {
                        Some(parent) => parent.children.push(el),
                        None => root = Some(el),
                    }
                }
            }
            Event::End(_) => {
                let el = stack.pop().expect("the reader checks that end tags match");
                match stack.last_mut() {
                    Some(parent) => parent.children.push(el),
                    None => root = Some(el),
                }
            }
            Event::Text(t) => {
                if let Some(el) = stack.last_mut() {
                    let s = t.unescape().map_err(|e| format!("line {}: bad text: {e}", line_at(pos)))?;
                    el.text.push_str(&s);
                }
            }
            Event::CData(c) => {
                if let Some(el) = stack.last_mut() {
                    el.text.push_str(&String::from_utf8_lossy(&c.into_inner()));
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !stack.is_empty() {
        return Err(format!("the element <{}> is not closed", stack.last().map_or("", |e| e.name.as_str())));
    }
    root.ok_or_else(|| "the document has no root element".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn namespaces_resolve_whatever_the_prefix() {
        let root = parse(
            "<?xml version=\"1.0\"?>\n<a:Root xmlns:a=\"urn:x\" b:k=\"1\" xmlns:b=\"urn:y\">\n  <a:Child v=\"&lt;2\">t<![CDATA[<u>]]></a:Child><Free/></a:Root>",
        )
        .unwrap();
        assert_eq!((root.name.as_str(), root.namespace.as_deref()), ("Root", Some("urn:x")));
        assert_eq!(root.attribute("k"), Some("1"));
        let c = root.child("Child").unwrap();
        assert_eq!((c.attribute("v"), c.text.as_str(), c.line), (Some("<2"), "t<u>", 3));
        assert_eq!(root.child("Free").unwrap().namespace, None);
        assert!(parse("<a:R xmlns:a=\"u\"><b:C/></a:R>").unwrap_err().contains("prefix 'b'"));
        assert!(parse("<R><C></R>").is_err());
    }
}
