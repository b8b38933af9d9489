//! Buffer objects (GL 1.5, `GL_ARB_vertex_buffer_object`): the namespace,
//! the `GL_ARRAY_BUFFER` and `GL_ELEMENT_ARRAY_BUFFER` bindings, and the data
//! vertex arrays and indices are read from when a buffer is bound.

use crate::consts::*;
use std::collections::HashMap;

/// One buffer object.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Buffer {
    /// Its data store.
    pub data: Vec<u8>,
    /// `GL_BUFFER_USAGE`.
    pub usage: u32,
    /// The mapping, while mapped (`glMapBuffer`, `glMapBufferRange`).
    pub mapped: Option<Mapping>,
}

/// How a buffer is mapped.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Mapping {
    /// `GL_BUFFER_ACCESS`: `GL_READ_ONLY`, `GL_WRITE_ONLY` or `GL_READ_WRITE`.
    pub access: u32,
    /// `GL_BUFFER_ACCESS_FLAGS`: the `GL_MAP_*_BIT`s.
    pub flags: u32,
    /// `GL_BUFFER_MAP_OFFSET`.
    pub offset: usize,
    /// `GL_BUFFER_MAP_LENGTH`.
    pub length: usize,
}

/// Which binding point a buffer command names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BufferTarget {
    /// `GL_ARRAY_BUFFER`
    Array,
    /// `GL_ELEMENT_ARRAY_BUFFER`
    ElementArray,
    /// `GL_PIXEL_PACK_BUFFER`: where pixel reads write.
    PixelPack,
    /// `GL_PIXEL_UNPACK_BUFFER`: where pixel uploads read.
    PixelUnpack,
}

impl BufferTarget {
    /// The target of a `GLenum`.
    pub fn from_gl(e: u32) -> Option<BufferTarget> {
        match e {
            GL_ARRAY_BUFFER => Some(BufferTarget::Array),
            GL_ELEMENT_ARRAY_BUFFER => Some(BufferTarget::ElementArray),
            GL_PIXEL_PACK_BUFFER => Some(BufferTarget::PixelPack),
            GL_PIXEL_UNPACK_BUFFER => Some(BufferTarget::PixelUnpack),
            _ => None,
        }
    }
}

/// The buffer namespace and bindings.
#[derive(Clone, Debug, Default)]
pub struct Buffers {
    objects: HashMap<u32, Buffer>,
    /// The largest name generated or bound so far.
    largest_name: u32,
    /// `GL_ARRAY_BUFFER_BINDING`.
    pub array: u32,
    /// `GL_ELEMENT_ARRAY_BUFFER_BINDING`.
    pub element_array: u32,
    /// `GL_PIXEL_PACK_BUFFER_BINDING`.
    pub pixel_pack: u32,
    /// `GL_PIXEL_UNPACK_BUFFER_BINDING`.
    pub pixel_unpack: u32,
}

impl Buffers {
    /// `glGenBuffers`: `n` unused names, after the largest ever used (as
    /// Mesa's buffer namespace hands them out).
    pub fn generate(&mut self, n: usize) -> Vec<u32> {
        let first = self.largest_name.saturating_add(1);
        let names: Vec<u32> = (first..first.saturating_add(n as u32)).collect();
        self.largest_name = names.last().copied().unwrap_or(self.largest_name);
        names
    }

    /// The name bound to `target`.
    pub fn bound(&self, target: BufferTarget) -> u32 {
        match target {
            BufferTarget::Array => self.array,
            BufferTarget::ElementArray => self.element_array,
            BufferTarget::PixelPack => self.pixel_pack,
            BufferTarget::PixelUnpack => self.pixel_unpack,
        }
    }

    /// `glBindBuffer`: bind (creating the object on first bind).
    pub fn bind(&mut self, target: BufferTarget, name: u32) {
        if name != 0 {
            self.objects.entry(name).or_default();
            self.largest_name = self.largest_name.max(name);
        }
        match target {
            BufferTarget::Array => self.array = name,
            BufferTarget::ElementArray => self.element_array = name,
            BufferTarget::PixelPack => self.pixel_pack = name,
            BufferTarget::PixelUnpack => self.pixel_unpack = name,
        }
    }

    /// `glDeleteBuffers` of one name; true when it existed (bindings to it revert to 0).
    pub fn delete(&mut self, name: u32) -> bool {
        if name == 0 || self.objects.remove(&name).is_none() {
            return false;
        }
        if self.array == name {
            self.array = 0;
        }
        for b in [&mut self.element_array, &mut self.pixel_pack, &mut self.pixel_unpack] {
            if *b == name {
                *b = 0;
            }
        }
        true
    }

    /// `glIsBuffer`.
    pub fn is_buffer(&self, name: u32) -> bool {
        self.objects.contains_key(&name)
    }

    /// The object bound to `target`, if any.
    pub fn bound_object(&mut self, target: BufferTarget) -> Option<&mut Buffer> {
        let name = self.bound(target);
        self.objects.get_mut(&name)
    }

    /// Where a pixel read writes `len` bytes given the application's pointer
    /// `p`: into the pack buffer at offset `p` when one is bound (`None` when
    /// that does not fit), else `p` itself.
    pub fn pack_target(&mut self, p: usize, len: usize) -> Option<usize> {
        if self.pixel_pack == 0 {
            return Some(p);
        }
        let b = self.objects.get_mut(&self.pixel_pack)?;
        // A mapped buffer is no command's destination (GL 1.5 §2.9).
        let fits = b.mapped.is_none() && p.checked_add(len)? <= b.data.len();
        fits.then(|| b.data.as_mut_ptr() as usize + p)
    }

    /// Where a pixel upload reads `len` bytes given the application's
    /// pointer `p`: the unpack buffer at offset `p` when one is bound.
    pub fn unpack_source(&self, p: usize, len: usize) -> Option<usize> {
        if self.pixel_unpack == 0 {
            return Some(p);
        }
        let b = self.objects.get(&self.pixel_unpack)?;
        // A mapped buffer is no command's source (GL 1.5 §2.9).
        let fits = b.mapped.is_none() && p.checked_add(len)? <= b.data.len();
        fits.then(|| b.data.as_ptr() as usize + p)
    }

    /// The data of buffer `name`.
    pub fn data(&self, name: u32) -> Option<&[u8]> {
        self.objects.get(&name).map(|b| b.data.as_slice())
    }
}
