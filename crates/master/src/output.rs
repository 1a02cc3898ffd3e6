//! CSV output of recorded rows.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::fmu::Value;
use crate::sink::Sink;
use crate::system::VarRef;

/// Streams rows `time,NAME.VAR,...` to a file, floats in shortest round-trip form.
pub struct CsvSink {
    path: PathBuf,
    out: BufWriter<File>,
}

impl CsvSink {
    pub fn create(path: &Path) -> Result<Self> {
        if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent).map_err(|e| Error::write(parent, e))?;
        }
        let f = File::create(path).map_err(|e| Error::write(path, e))?;
        Ok(CsvSink {
            path: path.to_path_buf(),
            out: BufWriter::new(f),
        })
    }
    fn err(&self, e: std::io::Error) -> Error {
        Error::write(&self.path, e)
    }
}

impl Sink for CsvSink {
    fn header(&mut self, names: &[VarRef]) -> Result<()> {
        let mut line = String::from("time");
        for n in names {
            line.push(',');
            line.push_str(&Value::Str(n.to_string()).to_string());
        }
        line.push('\n');
        self.out.write_all(line.as_bytes()).map_err(|e| self.err(e))
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()> {
        let mut line = format!("{time:?}");
        for v in values {
            line.push(',');
            line.push_str(&v.to_string());
        }
        line.push('\n');
        self.out.write_all(line.as_bytes()).map_err(|e| self.err(e))
    }
    fn finish(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| self.err(e))
    }
}
