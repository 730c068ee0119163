//! Error locations: where a refusal points in the user's files (`file:line` of a TOML key, a
//! URDF element, a TOML or XML syntax error). Imports nothing of the robot.

/// Where a message points: a file and, when known, a line.
pub(crate) struct Place<'a> {
    pub file: &'a str,
    pub text: &'a str,
}

impl Place<'_> {
    /// `file:line` of the first line containing every needle, or `file`.
    pub fn at(&self, needles: &[&str]) -> String {
        match self
            .text
            .lines()
            .position(|line| needles.iter().all(|n| line.contains(n)))
        {
            Some(i) => format!("{}:{}", self.file, i + 1),
            None => self.file.to_string(),
        }
    }

    /// `file:line` of the line that sets `key = ...`, or `file`.
    pub fn key(&self, key: &str) -> String {
        let sets = |line: &str| {
            line.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        };
        match self.text.lines().position(sets) {
            Some(i) => format!("{}:{}", self.file, i + 1),
            None => self.file.to_string(),
        }
    }

    /// A URDF element `<kind name="name"`.
    pub fn element(&self, kind: &str, name: &str) -> String {
        let quoted = [format!("name=\"{name}\""), format!("name='{name}'")];
        for q in &quoted {
            let here = self.at(&[&format!("<{kind}"), q]);
            if here != self.file {
                return here;
            }
        }
        self.file.to_string()
    }
}

/// A TOML refusal as one line `file:line: message`, with the shape of a valid line when the
/// parser says what it expected.
pub(crate) fn toml_error(file: &str, text: &str, e: &toml::de::Error) -> String {
    let line = e
        .span()
        .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
    let mut message = e.message().replace('\n', " ");
    if message.contains("expected") || message.contains("invalid") {
        message.push_str(
            " (a valid line is `key = value`: numbers as 0.5 or 1e-3, text in quotes as \"name\", \
             lists as [0.1, 0.2], tables as [motor])",
        );
    }
    match line {
        Some(l) => format!("{file}:{l}: {message}"),
        None => format!("{file}: {message}"),
    }
}

/// The line of the first XML syntax error, found by reading the text with quick-xml (urdf-rs
/// reports none).
pub(super) fn xml_error_line(text: &str) -> Option<usize> {
    let mut reader = quick_xml::Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Eof) => return None,
            Ok(_) => {}
            Err(_) => {
                let at = (reader.error_position() as usize).min(text.len());
                return Some(text[..at].matches('\n').count() + 1);
            }
        }
    }
}
