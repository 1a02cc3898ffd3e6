//! Where recorded rows go: the [`Sink`] trait and the sinks that keep or route rows in
//! memory (the CSV file is [`crate::output`]).

use crate::error::Result;
use crate::fmu::Value;
use crate::system::VarRef;

/// Where recorded rows go.
pub trait Sink {
    fn header(&mut self, names: &[VarRef]) -> Result<()>;
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()>;
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// Rows kept in memory as numbers.
#[derive(Debug, Default, Clone)]
pub struct Recording {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
}

impl Recording {
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }
}

impl Sink for Recording {
    fn header(&mut self, names: &[VarRef]) -> Result<()> {
        self.names = names.iter().map(|n| n.to_string()).collect();
        self.columns = vec![Vec::new(); names.len()];
        Ok(())
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()> {
        self.time.push(time);
        for (c, v) in self.columns.iter_mut().zip(values) {
            c.push(v.as_f64());
        }
        Ok(())
    }
}

/// Passes on only some of the recorded columns (by index into the recorded list).
pub struct Select<'a> {
    pub sink: &'a mut dyn Sink,
    pub columns: Vec<usize>,
    buf: Vec<Value>,
}

impl<'a> Select<'a> {
    pub fn new(sink: &'a mut dyn Sink, columns: Vec<usize>) -> Self {
        Select {
            sink,
            columns,
            buf: Vec::new(),
        }
    }
}

impl Sink for Select<'_> {
    fn header(&mut self, names: &[VarRef]) -> Result<()> {
        let picked: Vec<VarRef> = self.columns.iter().map(|&i| names[i].clone()).collect();
        self.sink.header(&picked)
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()> {
        self.buf.clear();
        self.buf
            .extend(self.columns.iter().map(|&i| values[i].clone()));
        self.sink.row(time, &self.buf)
    }
    fn finish(&mut self) -> Result<()> {
        self.sink.finish()
    }
}

/// Both sinks.
pub struct Tee<'a>(pub &'a mut dyn Sink, pub &'a mut dyn Sink);

impl Sink for Tee<'_> {
    fn header(&mut self, names: &[VarRef]) -> Result<()> {
        self.0.header(names)?;
        self.1.header(names)
    }
    fn row(&mut self, time: f64, values: &[Value]) -> Result<()> {
        self.0.row(time, values)?;
        self.1.row(time, values)
    }
    fn finish(&mut self) -> Result<()> {
        self.0.finish()?;
        self.1.finish()
    }
}
