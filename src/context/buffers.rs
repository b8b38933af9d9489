//! The buffer-object commands of [`Context`] (GL 1.5 /
//! `GL_ARB_vertex_buffer_object`), and resolving the vertex arrays and
//! indices that read from buffers into addresses for a draw.

use super::{ClientArrays, Context};
use crate::buffer::{BufferTarget, Mapping};
use crate::consts::*;
use crate::state::error::GlError;

impl Context {
    fn buffer_target(&mut self, target: u32) -> Option<BufferTarget> {
        let t = BufferTarget::from_gl(target);
        if t.is_none() {
            self.error.set(GlError::InvalidEnum);
        }
        t
    }

    /// `glGenBuffers`.
    pub fn gen_buffers(&mut self, n: i32) -> Vec<u32> {
        if n < 0 {
            self.error.set(GlError::InvalidValue);
            return Vec::new();
        }
        self.buffers.generate(n as usize)
    }

    /// `glDeleteBuffers`: arrays reading a deleted buffer draw nothing after.
    pub fn delete_buffers(&mut self, names: &[u32]) {
        for &name in names {
            if self.buffers.delete(name) {
                let arrays = &mut self.arrays;
                let all = [
                    &mut arrays.vertex,
                    &mut arrays.normal,
                    &mut arrays.color,
                    &mut arrays.edge_flag,
                    &mut arrays.secondary_color,
                    &mut arrays.fog_coord,
                ];
                for a in all.into_iter().chain(arrays.texcoord.iter_mut()) {
                    if a.buffer == name {
                        a.buffer = u32::MAX;
                    }
                }
            }
        }
    }

    /// `glBindBuffer`.
    pub fn bind_buffer(&mut self, target: u32, name: u32) {
        if let Some(t) = self.buffer_target(target) {
            self.buffers.bind(t, name);
        }
    }

    /// `glIsBuffer`.
    pub fn is_buffer(&self, name: u32) -> bool {
        self.buffers.is_buffer(name)
    }

    /// `glBufferData`: `data` `None` leaves the `size` bytes undefined (zero).
    pub fn buffer_data(&mut self, target: u32, size: isize, data: Option<&[u8]>, usage: u32) {
        let Some(t) = self.buffer_target(target) else { return };
        if !(GL_STREAM_DRAW..=GL_DYNAMIC_COPY).contains(&usage) || [0x88E3, 0x88E7].contains(&usage) {
            return self.error.set(GlError::InvalidEnum);
        }
        if size < 0 {
            return self.error.set(GlError::InvalidValue);
        }
        let Some(b) = self.buffers.bound_object(t) else {
            return self.error.set(GlError::InvalidOperation);
        };
        let mut store = Vec::new();
        if store.try_reserve_exact(size as usize).is_err() {
            return self.error.set(GlError::OutOfMemory);
        }
        match data {
            Some(d) => store.extend_from_slice(&d[..(size as usize).min(d.len())]),
            None => store.resize(size as usize, 0),
        }
        store.resize(size as usize, 0);
        b.data = store;
        b.usage = usage;
        b.mapped = None;
    }

    /// `glBufferSubData`.
    pub fn buffer_sub_data(&mut self, target: u32, offset: isize, data: &[u8]) {
        let Some(t) = self.buffer_target(target) else { return };
        let Some(b) = self.buffers.bound_object(t) else {
            return self.error.set(GlError::InvalidOperation);
        };
        if offset < 0 || offset as usize + data.len() > b.data.len() {
            return self.error.set(GlError::InvalidValue);
        }
        if b.mapped.is_some() {
            return self.error.set(GlError::InvalidOperation);
        }
        b.data[offset as usize..offset as usize + data.len()].copy_from_slice(data);
    }

    /// `glGetBufferSubData` into `out`.
    pub fn get_buffer_sub_data(&mut self, target: u32, offset: isize, out: &mut [u8]) {
        let Some(t) = self.buffer_target(target) else { return };
        let Some(b) = self.buffers.bound_object(t) else {
            return self.error.set(GlError::InvalidOperation);
        };
        if offset < 0 || offset as usize + out.len() > b.data.len() {
            return self.error.set(GlError::InvalidValue);
        }
        out.copy_from_slice(&b.data[offset as usize..offset as usize + out.len()]);
    }

    /// `glMapBuffer`: the data store's address (valid until unmapped).
    pub fn map_buffer(&mut self, target: u32, access: u32) -> *mut u8 {
        let Some(t) = self.buffer_target(target) else { return std::ptr::null_mut() };
        let flags = match access {
            GL_READ_ONLY => GL_MAP_READ_BIT,
            GL_WRITE_ONLY => GL_MAP_WRITE_BIT,
            GL_READ_WRITE => GL_MAP_READ_BIT | GL_MAP_WRITE_BIT,
            _ => {
                self.error.set(GlError::InvalidEnum);
                return std::ptr::null_mut();
            }
        };
        let Some(b) = self.buffers.bound_object(t) else {
            self.error.set(GlError::InvalidOperation);
            return std::ptr::null_mut();
        };
        // An empty store has nothing to map (Mesa: GL_INVALID_OPERATION).
        if b.mapped.is_some() || b.data.is_empty() {
            self.error.set(GlError::InvalidOperation);
            return std::ptr::null_mut();
        }
        b.mapped = Some(Mapping { access, flags, offset: 0, length: b.data.len() });
        b.data.as_mut_ptr()
    }

    /// `glMapBufferRange` (GL_ARB_map_buffer_range), validated as Mesa's
    /// `validate_map_buffer_range` does. The store is the mapping, so the
    /// invalidate, unsynchronized and flush bits change nothing.
    pub fn map_buffer_range(&mut self, target: u32, offset: isize, length: isize, flags: u32) -> *mut u8 {
        let Some(t) = self.buffer_target(target) else { return std::ptr::null_mut() };
        let fail = |c: &mut Self, e| {
            c.error.set(e);
            std::ptr::null_mut()
        };
        if !self.outside_begin() {
            return std::ptr::null_mut();
        }
        if offset < 0 || length < 0 {
            return fail(self, GlError::InvalidValue);
        }
        if length == 0 {
            return fail(self, GlError::InvalidOperation);
        }
        let allowed = GL_MAP_READ_BIT
            | GL_MAP_WRITE_BIT
            | GL_MAP_INVALIDATE_RANGE_BIT
            | GL_MAP_INVALIDATE_BUFFER_BIT
            | GL_MAP_FLUSH_EXPLICIT_BIT
            | GL_MAP_UNSYNCHRONIZED_BIT;
        if flags & !allowed != 0 {
            return fail(self, GlError::InvalidValue);
        }
        let read_only_forbidden =
            GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT | GL_MAP_UNSYNCHRONIZED_BIT;
        if flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) == 0
            || (flags & GL_MAP_READ_BIT != 0 && flags & read_only_forbidden != 0)
            || (flags & GL_MAP_FLUSH_EXPLICIT_BIT != 0 && flags & GL_MAP_WRITE_BIT == 0)
        {
            return fail(self, GlError::InvalidOperation);
        }
        let Some(b) = self.buffers.bound_object(t) else {
            return fail(self, GlError::InvalidOperation);
        };
        let (offset, length) = (offset as usize, length as usize);
        if offset.checked_add(length).is_none_or(|end| end > b.data.len()) {
            return fail(self, GlError::InvalidValue);
        }
        if b.mapped.is_some() {
            return fail(self, GlError::InvalidOperation);
        }
        let access = match flags & (GL_MAP_READ_BIT | GL_MAP_WRITE_BIT) {
            GL_MAP_READ_BIT => GL_READ_ONLY,
            GL_MAP_WRITE_BIT => GL_WRITE_ONLY,
            _ => GL_READ_WRITE,
        };
        b.mapped = Some(Mapping { access, flags, offset, length });
        b.data[offset..].as_mut_ptr()
    }

    /// `glFlushMappedBufferRange`: checks only (the mapping is the store).
    pub fn flush_mapped_buffer_range(&mut self, target: u32, offset: isize, length: isize) {
        let Some(t) = self.buffer_target(target) else { return };
        let Some(b) = self.buffers.bound_object(t) else {
            return self.error.set(GlError::InvalidOperation);
        };
        let Some(m) = b.mapped.filter(|m| m.flags & GL_MAP_FLUSH_EXPLICIT_BIT != 0) else {
            return self.error.set(GlError::InvalidOperation);
        };
        if offset < 0 || length < 0 || offset as usize + length as usize > m.length {
            self.error.set(GlError::InvalidValue);
        }
    }

    /// `glUnmapBuffer`.
    pub fn unmap_buffer(&mut self, target: u32) -> bool {
        let Some(t) = self.buffer_target(target) else { return false };
        match self.buffers.bound_object(t) {
            Some(b) if b.mapped.is_some() => {
                b.mapped = None;
                true
            }
            _ => {
                self.error.set(GlError::InvalidOperation);
                false
            }
        }
    }

    /// `glGetBufferParameteriv`.
    pub fn get_buffer_parameter(&mut self, target: u32, pname: u32) -> Option<i32> {
        let t = self.buffer_target(target)?;
        let Some(b) = self.buffers.bound_object(t) else {
            self.error.set(GlError::InvalidOperation);
            return None;
        };
        Some(match pname {
            GL_BUFFER_SIZE => b.data.len() as i32,
            GL_BUFFER_USAGE => b.usage as i32,
            GL_BUFFER_ACCESS => b.mapped.map_or(GL_READ_WRITE, |m| m.access) as i32,
            GL_BUFFER_ACCESS_FLAGS => b.mapped.map_or(0, |m| m.flags) as i32,
            GL_BUFFER_MAP_OFFSET => b.mapped.map_or(0, |m| m.offset) as i32,
            GL_BUFFER_MAP_LENGTH => b.mapped.map_or(0, |m| m.length) as i32,
            GL_BUFFER_MAPPED => b.mapped.is_some() as i32,
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        })
    }

    /// `glGetBufferPointerv(GL_BUFFER_MAP_POINTER)`.
    pub fn buffer_map_pointer(&mut self, target: u32) -> *mut u8 {
        let Some(t) = self.buffer_target(target) else { return std::ptr::null_mut() };
        match self.buffers.bound_object(t) {
            Some(b) if let Some(m) = b.mapped => b.data[m.offset..].as_mut_ptr(),
            Some(_) => std::ptr::null_mut(),
            None => {
                self.error.set(GlError::InvalidOperation);
                std::ptr::null_mut()
            }
        }
    }

    /// The buffer bindings of `glGet` (`None` when `pname` is not one).
    pub(super) fn buffer_get(&self, pname: u32) -> Option<Vec<f64>> {
        let a = &self.arrays;
        let name = |b: u32| vec![if b == u32::MAX { 0.0 } else { b as f64 }];
        Some(match pname {
            GL_ARRAY_BUFFER_BINDING => name(self.buffers.array),
            GL_ELEMENT_ARRAY_BUFFER_BINDING => name(self.buffers.element_array),
            GL_PIXEL_PACK_BUFFER_BINDING => name(self.buffers.pixel_pack),
            GL_PIXEL_UNPACK_BUFFER_BINDING => name(self.buffers.pixel_unpack),
            GL_VERTEX_ARRAY_BUFFER_BINDING => name(a.vertex.buffer),
            GL_NORMAL_ARRAY_BUFFER_BINDING => name(a.normal.buffer),
            GL_COLOR_ARRAY_BUFFER_BINDING => name(a.color.buffer),
            GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING => name(a.texcoord[self.state.texture.client_active].buffer),
            GL_EDGE_FLAG_ARRAY_BUFFER_BINDING => name(a.edge_flag.buffer),
            GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING => name(a.secondary_color.buffer),
            GL_FOG_COORDINATE_ARRAY_BUFFER_BINDING => name(a.fog_coord.buffer),
            GL_INDEX_ARRAY_BUFFER_BINDING => name(a.index.buffer),
            _ => return None,
        })
    }

    /// The client arrays with addresses for a draw reading elements up to
    /// `last`: arrays in buffer objects point into their data stores. `None`
    /// when an enabled array would read past its buffer's end (or from a
    /// deleted one): the draw then draws nothing rather than read outside.
    pub fn resolved_arrays(&self, last: Option<usize>) -> Option<ClientArrays> {
        let mut arrays = self.arrays;
        let all = [&mut arrays.vertex, &mut arrays.normal, &mut arrays.color, &mut arrays.edge_flag];
        for a in all.into_iter().chain(arrays.texcoord.iter_mut()) {
            if !a.enabled || a.buffer == 0 {
                continue;
            }
            let data = self.buffers.data(a.buffer)?;
            if let Some(last) = last {
                let end = a
                    .address
                    .checked_add(last.checked_mul(a.effective_stride())?)?
                    .checked_add(a.size as usize * a.ty.size())?;
                if end > data.len() {
                    return None;
                }
            }
            a.address += data.as_ptr() as usize;
            a.buffer = 0;
        }
        Some(arrays)
    }

    /// The address of `count` indices of `index_size` bytes at `indices`:
    /// an offset into the element array buffer when one is bound (`None`
    /// when they would lie outside it).
    pub fn resolved_indices(&self, indices: usize, count: usize, index_size: usize) -> Option<usize> {
        if self.buffers.element_array == 0 {
            return (indices != 0).then_some(indices);
        }
        let data = self.buffers.data(self.buffers.element_array)?;
        let end = indices.checked_add(count.checked_mul(index_size)?)?;
        (end <= data.len()).then(|| data.as_ptr() as usize + indices)
    }
}
