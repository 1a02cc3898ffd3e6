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
    /// The row being written, kept between rows: formatting each value into its own `String`
    /// cost an allocation and a copy per value, more than the shortest-form digits themselves.
    line: String,
    digits: zmij::Buffer,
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
            line: String::new(),
            digits: zmij::Buffer::new(),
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
        use std::fmt::Write as _;
        let (line, digits) = (&mut self.line, &mut self.digits);
        line.clear();
        push_f64(line, digits, time);
        for v in values {
            line.push(',');
            match v {
                Value::Float(x) => push_f64(line, digits, *x),
                // Formatting into a String cannot fail.
                other => {
                    let _ = write!(line, "{other}");
                }
            }
        }
        line.push('\n');
        let r = self.out.write_all(self.line.as_bytes());
        r.map_err(|e| self.err(e))
    }
    fn finish(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| self.err(e))
    }
}

/// Appends `v` to `out` exactly as `format!("{v:?}")` writes it (the shortest decimal that
/// reads back as `v`; positional from 1e-4 up to 1e16, with at least one fractional digit,
/// else `d.ddde-N`), from zmij's shortest digits: std's formatter spent about a fifth of a
/// recorded demo case. zmij writes the same digits (both give the shortest round trip nearest
/// to `v`), in std's layout within the positional range and in its own outside it (`1.5e-07`,
/// `0.00005`), which this re-lays; where `v` lies
/// exactly halfway between two shortest candidates the two break the tie differently, so
/// there ([`may_tie`]) std writes it.
fn push_f64(out: &mut String, buf: &mut zmij::Buffer, v: f64) {
    if !v.is_finite() || v == 0.0 || may_tie(v.abs()) {
        // NaN, inf, -inf, 0.0, -0.0: std's own text.
        use std::fmt::Write as _;
        let _ = write!(out, "{v:?}");
        return;
    }
    let a = v.abs();
    let text = buf.format_finite(a);
    if v < 0.0 {
        out.push('-');
    }
    // From 1e-4 up to 1e16 zmij lays the digits out positionally as std does.
    if (1e-4..1e16).contains(&a) {
        out.push_str(text);
        return;
    }
    // The significant digits and the decimal exponent e of 0.d₁d₂… × 10^e.
    let (mantissa, exp10) = match text.split_once('e') {
        Some((m, e)) => (m, e.parse::<i32>().unwrap_or(0)),
        None => (text, 0),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let mut digits = [0u8; 40];
    let mut n = 0;
    let mut point = exp10 + int.len() as i32;
    for &c in int.as_bytes().iter().chain(frac.as_bytes()) {
        if n == 0 && c == b'0' {
            point -= 1;
        } else if n < digits.len() {
            digits[n] = c;
            n += 1;
        }
    }
    while n > 1 && digits[n - 1] == b'0' {
        n -= 1;
    }
    let d = &digits[..n];
    fn ascii(b: &[u8]) -> &str {
        std::str::from_utf8(b).unwrap_or("")
    }
    // Outside it std writes `d.ddde-N`, zmij `d.ddde-NN` (or positionally down to 1e-5).
    out.push_str(ascii(&d[..1]));
    if n > 1 {
        out.push('.');
        out.push_str(ascii(&d[1..]));
    }
    use std::fmt::Write as _;
    let _ = write!(out, "e{}", point - 1);
}

/// Whether the positive, finite `a` can lie halfway between two shortest decimals: only when
/// its exact decimal expansion has at most 18 significant digits (a shortest form has at most
/// 17, a midpoint one digit more). `a = m 2^e`, m odd: for e < 0 the expansion is m 5^-e
/// shifted (its digits, with no trailing zero), beyond 10^18 once -e > 26; for e ≥ 0 the
/// integer m 2^e less its trailing zeros; past u128 (a ≥ 2^127), answered yes.
fn may_tie(a: f64) -> bool {
    const LIMIT: u128 = 1_000_000_000_000_000_000;
    let bits = a.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1 << 52) - 1);
    let (mut m, mut e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1 << 52), biased - 1075)
    };
    let tz = m.trailing_zeros();
    m >>= tz;
    e += tz as i32;
    if e < 0 {
        -e <= 26 && u128::from(m) * 5u128.pow((-e) as u32) < LIMIT
    } else if e + (64 - m.leading_zeros() as i32) > 127 {
        true
    } else {
        let mut n = u128::from(m) << e;
        while n % 10 == 0 {
            n /= 10;
        }
        n < LIMIT
    }
}

#[cfg(test)]
mod tests {
    use super::push_f64;

    fn check(v: f64, buf: &mut zmij::Buffer) {
        let mut got = String::new();
        push_f64(&mut got, buf, v);
        assert_eq!(got, format!("{v:?}"), "bits {:#x}", v.to_bits());
    }

    /// The CSV's floats are std's `{:?}` text to the byte (the demo's CSVs compare with `cmp`
    /// across builds): on every kind of value, and at both ends of the positional range.
    #[test]
    fn floats_print_as_std_debug() {
        let mut buf = zmij::Buffer::new();
        let special = [
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            5e-324,
            1.0,
            0.1,
            1.0 / 3.0,
            123456789.0,
            1e15,
            9999999999999998.0,
            1e16,
            1e-4,
            9.999999999999999e-5,
            1e-5,
            2.5e-6,
            1e-300,
            1.7976931348623157e308,
            // Exactly halfway between two 17-digit forms: std rounds the tie up, zmij to even.
            f64::from_bits(0x4315_50f7_dca7_0001),
        ];
        for v in special {
            check(v, &mut buf);
            check(-v, &mut buf);
        }
        for e in -330..=310 {
            for m in [1.0, 1.5, 2.0, 9.999999999999999, 3.0000000000000004] {
                let v = m * 10f64.powi(e);
                check(v, &mut buf);
                check(v.next_up(), &mut buf);
                check(v.next_down(), &mut buf);
            }
        }
        // Random bit patterns (a fixed xorshift; NaN payloads print as NaN too).
        let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
        for _ in 0..2_000_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            check(f64::from_bits(x), &mut buf);
        }
        // Values as a simulation records them: times on a grid, forces, small displacements.
        for i in 0..200_000u32 {
            let t = f64::from(i) * 1e-5;
            check(t, &mut buf);
            check((t * 977.0).sin() * 1e3, &mut buf);
            check((t * 311.0).cos() * 2e-5, &mut buf);
        }
    }
}
