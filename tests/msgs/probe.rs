//! A serializer that records the shape of a value: struct names, field names in order,
//! primitive types, sequences and fixed arrays (with their first element's shape).

use std::fmt;

use serde::ser::{self, Impossible, Serialize};

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Shape {
    Prim(&'static str),
    Struct {
        name: &'static str,
        fields: Vec<(&'static str, Shape)>,
    },
    /// A length-prefixed sequence; the element's shape if it had one.
    Seq(Option<Box<Shape>>),
    /// A fixed-length array (serde tuple): length and first element's shape.
    Array(usize, Option<Box<Shape>>),
}

#[derive(Debug)]
pub(crate) struct ProbeError(String);

impl fmt::Display for ProbeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ProbeError {}

impl ser::Error for ProbeError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        ProbeError(msg.to_string())
    }
}

pub(crate) struct Probe;

fn unsupported<T>(what: &str) -> Result<T, ProbeError> {
    Err(ProbeError(format!("{what} has no .msg equivalent")))
}

impl ser::Serializer for Probe {
    type Ok = Shape;
    type Error = ProbeError;
    type SerializeSeq = SeqProbe;
    type SerializeTuple = SeqProbe;
    type SerializeTupleStruct = SeqProbe;
    type SerializeTupleVariant = Impossible<Shape, ProbeError>;
    type SerializeMap = Impossible<Shape, ProbeError>;
    type SerializeStruct = StructProbe;
    type SerializeStructVariant = Impossible<Shape, ProbeError>;

    fn serialize_bool(self, _: bool) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("bool"))
    }
    fn serialize_i8(self, _: i8) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int8"))
    }
    fn serialize_i16(self, _: i16) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int16"))
    }
    fn serialize_i32(self, _: i32) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int32"))
    }
    fn serialize_i64(self, _: i64) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("int64"))
    }
    fn serialize_u8(self, _: u8) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint8"))
    }
    fn serialize_u16(self, _: u16) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint16"))
    }
    fn serialize_u32(self, _: u32) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint32"))
    }
    fn serialize_u64(self, _: u64) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("uint64"))
    }
    fn serialize_f32(self, _: f32) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("float32"))
    }
    fn serialize_f64(self, _: f64) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("float64"))
    }
    fn serialize_char(self, _: char) -> Result<Shape, ProbeError> {
        unsupported("char (a u32 in CDR)")
    }
    fn serialize_str(self, _: &str) -> Result<Shape, ProbeError> {
        Ok(Shape::Prim("string"))
    }
    fn serialize_bytes(self, _: &[u8]) -> Result<Shape, ProbeError> {
        Ok(Shape::Seq(Some(Box::new(Shape::Prim("uint8")))))
    }
    fn serialize_none(self) -> Result<Shape, ProbeError> {
        unsupported("Option")
    }
    fn serialize_some<T: ?Sized + Serialize>(self, _: &T) -> Result<Shape, ProbeError> {
        unsupported("Option")
    }
    fn serialize_unit(self) -> Result<Shape, ProbeError> {
        unsupported("()")
    }
    fn serialize_unit_struct(self, name: &'static str) -> Result<Shape, ProbeError> {
        unsupported(name)
    }
    fn serialize_unit_variant(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<Shape, ProbeError> {
        unsupported(name)
    }
    fn serialize_newtype_struct<T: ?Sized + Serialize>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<Shape, ProbeError> {
        // Transparent in CDR.
        value.serialize(Probe)
    }
    fn serialize_newtype_variant<T: ?Sized + Serialize>(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<Shape, ProbeError> {
        unsupported(name)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<SeqProbe, ProbeError> {
        Ok(SeqProbe {
            fixed: None,
            first: None,
        })
    }
    fn serialize_tuple(self, len: usize) -> Result<SeqProbe, ProbeError> {
        Ok(SeqProbe {
            fixed: Some(len),
            first: None,
        })
    }
    fn serialize_tuple_struct(self, _: &'static str, len: usize) -> Result<SeqProbe, ProbeError> {
        Ok(SeqProbe {
            fixed: Some(len),
            first: None,
        })
    }
    fn serialize_tuple_variant(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, ProbeError> {
        unsupported(name)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, ProbeError> {
        unsupported("map")
    }
    fn serialize_struct(self, name: &'static str, _: usize) -> Result<StructProbe, ProbeError> {
        Ok(StructProbe {
            name,
            fields: Vec::new(),
        })
    }
    fn serialize_struct_variant(
        self,
        name: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, ProbeError> {
        unsupported(name)
    }
}

pub(crate) struct SeqProbe {
    fixed: Option<usize>,
    first: Option<Box<Shape>>,
}

impl SeqProbe {
    fn element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        // The first element stands for all (samples put a populated one first).
        let shape = value.serialize(Probe)?;
        if self.first.is_none() {
            self.first = Some(Box::new(shape));
        }
        Ok(())
    }

    fn finish(self) -> Shape {
        match self.fixed {
            Some(len) => Shape::Array(len, self.first),
            None => Shape::Seq(self.first),
        }
    }
}

impl ser::SerializeSeq for SeqProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        self.element(value)
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(self.finish())
    }
}

impl ser::SerializeTuple for SeqProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_element<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        self.element(value)
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(self.finish())
    }
}

impl ser::SerializeTupleStruct for SeqProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_field<T: ?Sized + Serialize>(&mut self, value: &T) -> Result<(), ProbeError> {
        self.element(value)
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(self.finish())
    }
}

pub(crate) struct StructProbe {
    name: &'static str,
    fields: Vec<(&'static str, Shape)>,
}

impl ser::SerializeStruct for StructProbe {
    type Ok = Shape;
    type Error = ProbeError;
    fn serialize_field<T: ?Sized + Serialize>(
        &mut self,
        key: &'static str,
        value: &T,
    ) -> Result<(), ProbeError> {
        self.fields.push((key, value.serialize(Probe)?));
        Ok(())
    }
    fn skip_field(&mut self, key: &'static str) -> Result<(), ProbeError> {
        Err(ProbeError(format!(
            "field {key} is skipped (CDR is positional)"
        )))
    }
    fn end(self) -> Result<Shape, ProbeError> {
        Ok(Shape::Struct {
            name: self.name,
            fields: self.fields,
        })
    }
}
