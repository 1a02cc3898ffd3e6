//! Values of FMU variables as the master moves them around.

use std::fmt;

use super::model_description::VarType;

/// One scalar value. Float32 travels as f64, every signed integer type and Enumeration as i64,
/// every unsigned one as u64.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Float(f64),
    Int(i64),
    UInt(u64),
    Bool(bool),
    Str(String),
}

impl Value {
    /// Parse text (a `--set` value, a start attribute, an SSV value) as a value of type `ty`.
    /// Enumerations accept an item name from `items` or its integer.
    pub fn parse(ty: VarType, s: &str, items: &[(String, i64)]) -> Result<Value, String> {
        let t = s.trim();
        let bad = || format!("`{s}` is not a valid {ty} value");
        let int_in = |lo: i64, hi: i64| -> Result<Value, String> {
            let v: i64 = t.parse().map_err(|_| bad())?;
            if v < lo || v > hi {
                return Err(format!("{v} is out of range for {ty}"));
            }
            Ok(Value::Int(v))
        };
        let uint_in = |hi: u64| -> Result<Value, String> {
            let v: u64 = t.parse().map_err(|_| bad())?;
            if v > hi {
                return Err(format!("{v} is out of range for {ty}"));
            }
            Ok(Value::UInt(v))
        };
        match ty {
            VarType::Float64 | VarType::Float32 => {
                let v: f64 = match t {
                    "inf" | "INF" | "+inf" => f64::INFINITY,
                    "-inf" | "-INF" => f64::NEG_INFINITY,
                    _ => t.parse().map_err(|_| bad())?,
                };
                Ok(Value::Float(if ty == VarType::Float32 {
                    v as f32 as f64
                } else {
                    v
                }))
            }
            VarType::Int8 => int_in(i8::MIN as i64, i8::MAX as i64),
            VarType::Int16 => int_in(i16::MIN as i64, i16::MAX as i64),
            VarType::Int32 => int_in(i32::MIN as i64, i32::MAX as i64),
            VarType::Int64 => int_in(i64::MIN, i64::MAX),
            VarType::UInt8 => uint_in(u8::MAX as u64),
            VarType::UInt16 => uint_in(u16::MAX as u64),
            VarType::UInt32 => uint_in(u32::MAX as u64),
            VarType::UInt64 => uint_in(u64::MAX),
            VarType::Boolean => match t {
                "true" | "1" | "True" | "TRUE" => Ok(Value::Bool(true)),
                "false" | "0" | "False" | "FALSE" => Ok(Value::Bool(false)),
                _ => Err(bad()),
            },
            VarType::String => Ok(Value::Str(s.to_string())),
            VarType::Enumeration => {
                if let Some((_, v)) = items.iter().find(|(n, _)| n == t) {
                    return Ok(Value::Int(*v));
                }
                let v: i64 = t.parse().map_err(|_| {
                    let names: Vec<&str> = items.iter().map(|(n, _)| n.as_str()).collect();
                    format!(
                        "`{s}` is not an item of the enumeration ({})",
                        names.join(", ")
                    )
                })?;
                if !items.is_empty() && !items.iter().any(|(_, x)| *x == v) {
                    return Err(format!("{v} is not a value of the enumeration"));
                }
                Ok(Value::Int(v))
            }
            VarType::Binary | VarType::Clock => Err(format!("{ty} values are not supported")),
        }
    }

    /// The value as a number (for plots, error estimates, event detection).
    pub fn as_f64(&self) -> f64 {
        match self {
            Value::Float(v) => *v,
            Value::Int(v) => *v as f64,
            Value::UInt(v) => *v as f64,
            Value::Bool(b) => f64::from(u8::from(*b)),
            Value::Str(_) => f64::NAN,
        }
    }

    /// The value as a signed integer (Set of the integer types).
    pub(crate) fn as_i64(&self) -> i64 {
        match self {
            Value::Int(i) => *i,
            Value::UInt(u) => *u as i64,
            other => other.as_f64() as i64,
        }
    }

    /// The value as an unsigned integer (Set of the unsigned types).
    pub fn as_u64(&self) -> u64 {
        match self {
            Value::UInt(u) => *u,
            Value::Int(i) => *i as u64,
            other => other.as_f64() as u64,
        }
    }

    /// The values as C strings for a Set of String variables (an interior NUL cannot cross
    /// the C ABI and is dropped).
    pub(crate) fn c_strings(values: &[Value]) -> Vec<std::ffi::CString> {
        values
            .iter()
            .map(|v| {
                let s = match v {
                    Value::Str(s) => s.replace('\0', ""),
                    other => other.to_string(),
                };
                std::ffi::CString::new(s).unwrap_or_default()
            })
            .collect()
    }

    /// A zero value of the master's representation of type `ty`.
    pub fn zero(ty: VarType) -> Value {
        match ty {
            VarType::Float32 | VarType::Float64 => Value::Float(0.0),
            VarType::UInt8 | VarType::UInt16 | VarType::UInt32 | VarType::UInt64 => Value::UInt(0),
            VarType::Boolean => Value::Bool(false),
            VarType::String => Value::Str(String::new()),
            _ => Value::Int(0),
        }
    }
}

/// CSV text: floats in the shortest form that reads back to the same double.
impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Float(v) => write!(f, "{v:?}"),
            Value::Int(v) => write!(f, "{v}"),
            Value::UInt(v) => write!(f, "{v}"),
            Value::Bool(b) => write!(f, "{}", u8::from(*b)),
            Value::Str(s) => {
                if s.contains([',', '"', '\n', '\r']) {
                    write!(f, "\"{}\"", s.replace('"', "\"\""))
                } else {
                    f.write_str(s)
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_and_prints_round_trip() {
        let v = Value::parse(VarType::Float64, "0.1", &[]).unwrap();
        assert_eq!(v.to_string().parse::<f64>().unwrap(), 0.1);
        let tiny = Value::Float(1.234_567_890_123_456_7e-300);
        assert_eq!(
            tiny.to_string().parse::<f64>().unwrap(),
            1.234_567_890_123_456_7e-300
        );
        assert!(Value::parse(VarType::Int8, "300", &[]).is_err());
        assert_eq!(
            Value::parse(VarType::Boolean, "false", &[]).unwrap(),
            Value::Bool(false)
        );
        let items = vec![("off".to_string(), 0), ("on".to_string(), 1)];
        assert_eq!(
            Value::parse(VarType::Enumeration, "on", &items).unwrap(),
            Value::Int(1)
        );
        assert!(Value::parse(VarType::Enumeration, "7", &items).is_err());
        assert_eq!(Value::Str("a,b".into()).to_string(), "\"a,b\"");
    }
}
