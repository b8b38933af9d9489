//! The texture commands of [`Context`]: objects, images, parameters,
//! environment, coordinate generation and units, with the errors GL names.

use super::Context;
use crate::consts::*;
use crate::state::error::GlError;
use crate::texture::env::{CombineFn, EnvMode, Operand, Source};
use crate::texture::sample::lerp8;
use crate::texture::unpack::{ClientFormat, ClientType, Layout, float_to_unorm8, unpack_rgba_f32, unpack_rgba8};
use crate::texture::{
    BaseFormat, Filter, Image, MAX_3D_TEXTURE_SIZE, MAX_TEXTURE_LEVELS, MAX_TEXTURE_SIZE, MAX_TEXTURE_UNITS, Target,
    TexGenMode, TextureObject, Wrap,
};

/// A `glTexImage` / `glTexSubImage` request as the application made it.
#[derive(Clone, Copy, Debug)]
pub struct TexImageArgs {
    /// `GL_TEXTURE_1D`, `GL_TEXTURE_2D`, a cube face or `GL_TEXTURE_3D`.
    pub target: u32,
    /// Mipmap level.
    pub level: i32,
    /// Internal format (`glTexImage` only).
    pub internal_format: i32,
    /// x, y and z offsets (`glTexSubImage` only).
    pub offset: [i32; 3],
    /// Width, height and depth (1 where the target has no such dimension).
    pub size: [i32; 3],
    /// Border width (`glTexImage` only).
    pub border: i32,
    /// Client format.
    pub format: u32,
    /// Client type.
    pub ty: u32,
}

impl Context {
    /// The bound object of `target` on the active unit, for modification.
    fn bound_mut(&mut self, target: Target) -> Option<&mut TextureObject> {
        let name = self.state.texture.unit().bound[target.index()];
        self.textures.get_mut(target, name)
    }

    fn bound(&self, target: Target) -> Option<&TextureObject> {
        let name = self.state.texture.unit().bound[target.index()];
        self.textures.get(target, name).map(|a| &**a)
    }

    /// The target of an image command or query: (target, cube face, is the
    /// proxy), or `GL_INVALID_ENUM`. A cube map's images are named by face
    /// (`GL_TEXTURE_CUBE_MAP_POSITIVE_X` + k), never by `GL_TEXTURE_CUBE_MAP`.
    fn image_target(&mut self, target: u32) -> Option<(Target, usize, bool)> {
        let t = match target {
            GL_PROXY_TEXTURE_1D => Some((Target::Texture1D, 0, true)),
            GL_PROXY_TEXTURE_2D => Some((Target::Texture2D, 0, true)),
            GL_PROXY_TEXTURE_CUBE_MAP => Some((Target::CubeMap, 0, true)),
            GL_PROXY_TEXTURE_3D => Some((Target::Texture3D, 0, true)),
            GL_PROXY_TEXTURE_RECTANGLE => Some((Target::Rectangle, 0, true)),
            GL_TEXTURE_RECTANGLE => Some((Target::Rectangle, 0, false)),
            GL_TEXTURE_3D => Some((Target::Texture3D, 0, false)),
            f if (GL_TEXTURE_CUBE_MAP_POSITIVE_X..GL_TEXTURE_CUBE_MAP_POSITIVE_X + 6).contains(&f) => {
                Some((Target::CubeMap, (f - GL_TEXTURE_CUBE_MAP_POSITIVE_X) as usize, false))
            }
            GL_TEXTURE_1D => Some((Target::Texture1D, 0, false)),
            GL_TEXTURE_2D => Some((Target::Texture2D, 0, false)),
            _ => None,
        };
        if t.is_none() {
            self.error.set(GlError::InvalidEnum);
        }
        t
    }

    /// The target of a texture command, or `GL_INVALID_ENUM`.
    fn texture_target(&mut self, target: u32) -> Option<Target> {
        let t = Target::from_gl(target);
        if t.is_none() {
            self.error.set(GlError::InvalidEnum);
        }
        t
    }

    /// `glGenTextures`.
    pub fn gen_textures(&mut self, n: i32) -> Vec<u32> {
        if n < 0 {
            self.error.set(GlError::InvalidValue);
            return Vec::new();
        }
        if !self.outside_begin() {
            return Vec::new();
        }
        self.textures.generate(n as usize)
    }

    /// `glDeleteTextures`: names bound on any unit revert to the default texture.
    pub fn delete_textures(&mut self, names: &[u32]) {
        if !self.outside_begin() {
            return;
        }
        self.fbo_flush();
        for &name in names {
            if self.fbos.has_texture(self.fbos.draw) {
                self.fbo_changed();
            }
            self.fbos.detach(name, true);
            if self.textures.delete(name) {
                for u in self.state.texture.units.iter_mut() {
                    for b in u.bound.iter_mut() {
                        if *b == name {
                            *b = 0;
                        }
                    }
                }
            }
        }
    }

    /// `glIsTexture`.
    pub fn is_texture(&mut self, name: u32) -> bool {
        self.outside_begin() && self.textures.is_texture(name)
    }

    /// `glBindTexture`.
    pub fn bind_texture(&mut self, target: u32, name: u32) {
        compile!(self; |c| c.bind_texture(target, name));
        if !self.outside_begin() {
            return;
        }
        let Some(t) = self.texture_target(target) else { return };
        if self.textures.bind(t, name).is_err() {
            return self.error.set(GlError::InvalidOperation);
        }
        self.state.texture.unit_mut().bound[t.index()] = name;
    }

    /// `glActiveTexture`.
    pub fn active_texture(&mut self, unit: u32) {
        compile!(self; |c| c.active_texture(unit));
        if !self.outside_begin() {
            return;
        }
        match unit.checked_sub(GL_TEXTURE0) {
            Some(i) if (i as usize) < MAX_TEXTURE_UNITS => self.state.texture.active = i as usize,
            _ => self.error.set(GlError::InvalidEnum),
        }
    }

    /// `glClientActiveTexture`.
    pub fn client_active_texture(&mut self, unit: u32) {
        match unit.checked_sub(GL_TEXTURE0) {
            Some(i) if (i as usize) < MAX_TEXTURE_UNITS => self.state.texture.client_active = i as usize,
            _ => self.error.set(GlError::InvalidEnum),
        }
    }

    /// Bytes the client data of a `glTexImage`/`glTexSubImage` covers
    /// (`depth` is `None` for 1D and 2D images), or `None` for arguments the
    /// command will reject anyway.
    pub fn tex_image_bytes(&self, width: i32, height: i32, depth: Option<i32>, format: u32, ty: u32) -> Option<usize> {
        if matches!(format, GL_COLOR_INDEX | GL_DEPTH_STENCIL) && depth.is_none() {
            return self.pixel_rect_bytes(width, height, format, ty);
        }
        let f = if format == GL_DEPTH_COMPONENT { ClientFormat::Red } else { ClientFormat::from_gl(format)? };
        let t = ClientType::from_gl(ty)?;
        if width < 0 || height < 0 || depth.is_some_and(|d| d < 0) {
            return None;
        }
        let (w, h) = (width as usize, height as usize);
        Some(match depth {
            None => Layout::unpack(&self.state.pixel_store, w, f, t).span(w, h),
            Some(d) => Layout::unpack_images(&self.state.pixel_store, w, h, f, t).span_images(w, h, d as usize),
        })
    }

    /// Validate format and type: `INVALID_ENUM` for unknown ones,
    /// `INVALID_OPERATION` for a packed type with the wrong format.
    fn client_format(&mut self, format: u32, ty: u32) -> Option<(ClientFormat, ClientType)> {
        if matches!(format, GL_DEPTH_COMPONENT | GL_STENCIL_INDEX) && ClientType::from_gl(ty).is_some() {
            // Depth values read as one component; stencil textures gerel has not.
            return match ClientType::from_gl(ty) {
                Some(t @ ClientType::Plain { .. }) if format == GL_DEPTH_COMPONENT => Some((ClientFormat::Red, t)),
                _ => {
                    self.error.set(GlError::InvalidOperation);
                    None
                }
            };
        }
        let (Some(f), Some(t)) = (ClientFormat::from_gl(format), ClientType::from_gl(ty)) else {
            self.error.set(GlError::InvalidEnum);
            return None;
        };
        if !t.fits(f) {
            self.error.set(GlError::InvalidOperation);
            return None;
        }
        Some((f, t))
    }

    /// `glTexImage1D` / `2D` / `3D`; `data` holds at least
    /// `tex_image_bytes` bytes, or is `None` for an image of undefined texels.
    pub fn tex_image(&mut self, a: TexImageArgs, data: Option<&[u8]>) {
        compile!(self, let data = data.map(|d| d.to_vec()), let ps = self.state.pixel_store;
            |c| c.with_unpack(ps, |c| c.tex_image(a, data.as_deref())));
        if !self.outside_begin() {
            return;
        }
        if let Some((plain, converted)) = self.converted_upload(a, data) {
            return self.with_plain_rgba(|c| c.tex_image(plain, converted.as_deref()));
        }
        // A framebuffer object may be drawing into this texture.
        self.fbo_flush();
        self.fbo_changed();
        let Some((target, face, proxy)) = self.image_target(a.target) else { return };
        let Some((format, ty)) = self.client_format(a.format, a.ty) else { return };
        let (max_size, max_levels) = max_size(target);
        if a.level < 0 || a.level as usize >= max_levels {
            return self.error.set(GlError::InvalidValue);
        }
        let Some(base) = BaseFormat::of_internal(a.internal_format) else {
            return self.error.set(GlError::InvalidValue);
        };
        // Depth data goes only into depth textures, and only depth data; 3D
        // textures have no depth formats (Mesa: INVALID_OPERATION).
        let depth_format = matches!(base, BaseFormat::Depth(_));
        if depth_format != (a.format == GL_DEPTH_COMPONENT) || (depth_format && target == Target::Texture3D) {
            return self.error.set(GlError::InvalidOperation);
        }
        let dims = target.dims();
        let b = a.border;
        // The sizes given, border included; a dimension the target lacks counts as 1 + 2·border.
        let given: [i32; 3] = std::array::from_fn(|k| if k < dims { a.size[k] } else { 1 + 2 * b });
        if !(0..=1).contains(&b) || given.iter().any(|&n| n < 2 * b) {
            return self.error.set(GlError::InvalidValue);
        }
        // Cube map faces are square.
        if target == Target::CubeMap && a.size[0] != a.size[1] {
            return self.error.set(GlError::InvalidValue);
        }
        let max = (max_size >> a.level) + 2 * b;
        let too_large = given.iter().any(|&n| n > max);
        // Inner sizes (border stripped) and the raw sizes the client data has.
        let inner: [usize; 3] = std::array::from_fn(|k| if k < dims { stripped(given[k], b) } else { 1 });
        let raw: [usize; 3] = std::array::from_fn(|k| if k < dims { given[k] as usize } else { 1 });
        let image = |texels, depth| Image {
            width: inner[0],
            height: inner[1],
            slices: inner[2],
            internal_format: a.internal_format,
            base,
            border: b,
            texels,
            depth,
        };
        if proxy {
            // A proxy only records whether the image would fit: its state is
            // the image's, or all zero when it would not.
            let level = TextureObject::slot(face, a.level as usize);
            let proxy_obj = &mut self.textures.proxies[target.index()];
            if too_large {
                if let Some(l) = proxy_obj.levels.get_mut(level) {
                    *l = None;
                }
            } else {
                proxy_obj.set_level(level, image(Vec::new(), Vec::new()));
            }
            return;
        }
        if too_large {
            return self.error.set(GlError::InvalidValue);
        }
        let count: usize = inner.iter().product();
        if !storage_fits(count, depth_format, self.state.pixel.transfer.is_identity()) {
            return self.error.set(GlError::OutOfMemory);
        }
        let (texels, depth) = match data {
            Some(d) => {
                let Some(unpacked) = self.unpack_image(d, raw, b as usize, target, format, ty, base) else {
                    return self.error.set(GlError::InvalidOperation);
                };
                unpacked
            }
            None if depth_format => (vec![[0, 0, 0, 255]; count], vec![0.0; count]),
            None => (vec![[0, 0, 0, 0]; count], Vec::new()),
        };
        let texels =
            if base == BaseFormat::Rgba { texels } else { texels.into_iter().map(|c| base.expand(c)).collect() };
        let level = TextureObject::slot(face, a.level as usize);
        if let Some(obj) = self.bound_mut(target) {
            obj.set_level(level, image(texels, depth));
            if obj.params.generate_mipmap && level == obj.params.levels[0].max(0) as usize {
                generate_mipmaps(obj, level);
            }
        }
    }

    /// Client data of a `raw[0]`×`raw[1]`×`raw[2]` image (border included) as
    /// texels and (for a depth format) depth values, the border stripped;
    /// `None` when `data` is shorter than the unpack state says it is.
    #[allow(clippy::too_many_arguments)]
    fn unpack_image(
        &self,
        data: &[u8],
        raw: [usize; 3],
        border: usize,
        target: Target,
        format: ClientFormat,
        ty: ClientType,
        base: BaseFormat,
    ) -> Option<(Vec<[u8; 4]>, Vec<f32>)> {
        let [w, h, d] = raw;
        let ps = &self.state.pixel_store;
        let layout = if target == Target::Texture3D {
            Layout::unpack_images(ps, w, h, format, ty)
        } else {
            Layout::unpack(ps, w, format, ty)
        };
        if data.len() < layout.span_images(w, h, d) {
            return None;
        }
        // A 3D image's border slices are dropped with the rest of the border.
        let slices = if target == Target::Texture3D { border..d - border } else { 0..1 };
        // Each slice's values are moved, not copied, where they are the
        // image (a 2D image without border): the copies had tripled the
        // memory an upload held.
        let (mut texels, mut depth) = (Vec::new(), Vec::new());
        for k in slices {
            let slice = &data[k * layout.image_stride..];
            if let BaseFormat::Depth(bits) = base {
                let z = strip_border(self.depth_values(slice, &layout, w, h, ty, bits), w, h, border, target);
                texels.extend(z.iter().map(|&z| depth_texel(z)));
                append_moved(&mut depth, z);
            } else {
                let part = strip_border(self.unpack_texels(slice, &layout, w, h, format, ty), w, h, border, target);
                append_moved(&mut texels, part);
            }
        }
        Some((texels, depth))
    }

    /// An upload whose client data gerel converts before unpacking: colour
    /// indices (1D and 2D) become RGBA bytes, `GL_DEPTH_STENCIL` words
    /// (GL_EXT_packed_depth_stencil) depth floats, both tightly packed. The
    /// request to make instead, and its data (`None` when it has none);
    /// `None` when the upload is not one, or was refused (its error recorded:
    /// the caller goes on to refuse the format, and that error stays).
    fn converted_upload(&mut self, a: TexImageArgs, data: Option<&[u8]>) -> Option<(TexImageArgs, Option<Vec<u8>>)> {
        let (w, h) = (a.size[0].max(0) as usize, a.size[1].max(0) as usize);
        let three_d = matches!(a.target, GL_TEXTURE_3D | GL_PROXY_TEXTURE_3D);
        match a.format {
            GL_COLOR_INDEX if !three_d => {
                let plain = TexImageArgs { format: GL_RGBA, ty: GL_UNSIGNED_BYTE, ..a };
                let Some(data) = data else { return Some((plain, None)) };
                match self.color_index_rgba(w, h, a.ty, data) {
                    Ok(colors) => Some((plain, Some(colors.iter().flat_map(|c| c.map(float_to_unorm8)).collect()))),
                    Err(e) => {
                        self.error.set(e);
                        None
                    }
                }
            }
            GL_DEPTH_STENCIL
                if !three_d && matches!(a.ty, GL_UNSIGNED_INT_24_8 | GL_FLOAT_32_UNSIGNED_INT_24_8_REV) =>
            {
                // The stencil is not kept: depth textures are sampled as depth.
                let plain = TexImageArgs { format: GL_DEPTH_COMPONENT, ty: GL_FLOAT, ..a };
                let Some(data) = data else { return Some((plain, None)) };
                let (depth, _) = self.unpack_depth_stencil(w, h, a.ty, data)?;
                Some((plain, Some(depth.iter().flat_map(|z| z.to_ne_bytes()).collect())))
            }
            _ => None,
        }
    }

    /// Run `f` with the default unpack state and no pixel transfer (for data
    /// already converted).
    fn with_plain_rgba(&mut self, f: impl FnOnce(&mut Self)) {
        let transfer = std::mem::take(&mut self.state.pixel.transfer);
        self.with_unpack(Default::default(), f);
        self.state.pixel.transfer = transfer;
    }

    /// Client depth values, scaled and biased (`glPixelTransfer`), clamped and
    /// stored as a `bits`-bit depth format holds them: Mesa truncates
    /// `d · (2^bits − 1)` (`_mesa_unpack_depth_span`), llvmpipe reads back
    /// `z · f32(1/(2^bits − 1))`.
    fn depth_values(&self, data: &[u8], layout: &Layout, w: usize, h: usize, t: ClientType, bits: u8) -> Vec<f32> {
        let [scale, bias] = self.state.pixel.transfer.depth;
        let raw = unpack_rgba_f32(data, layout, w, h, ClientFormat::Red, t);
        raw.iter().map(|c| quantize_depth((c[0] * scale + bias).clamp(0.0, 1.0), bits)).collect()
    }

    /// Client texels as RGBA8, through `glPixelTransfer` when it changes them.
    fn unpack_texels(
        &self,
        data: &[u8],
        layout: &Layout,
        w: usize,
        h: usize,
        f: ClientFormat,
        t: ClientType,
    ) -> Vec<[u8; 4]> {
        if self.state.pixel.transfer.is_identity() {
            return unpack_rgba8(data, layout, w, h, f, t);
        }
        let colors = unpack_rgba_f32(data, layout, w, h, f, t);
        colors.into_iter().map(|c| self.transfer_color(c).map(float_to_unorm8)).collect()
    }

    /// `glTexSubImage1D` / `2D` / `3D`.
    pub fn tex_sub_image(&mut self, a: TexImageArgs, data: &[u8]) {
        compile!(self, let data = data.to_vec(), let ps = self.state.pixel_store;
            |c| c.with_unpack(ps, |c| c.tex_sub_image(a, &data)));
        if !self.outside_begin() {
            return;
        }
        if let Some((plain, converted)) = self.converted_upload(a, Some(data)) {
            let converted = converted.unwrap_or_default();
            return self.with_plain_rgba(|c| c.tex_sub_image(plain, &converted));
        }
        self.fbo_flush();
        self.fbo_changed();
        let Some((target, face, false)) = self.image_target(a.target) else {
            return self.error.set(GlError::InvalidEnum);
        };
        let Some((format, ty)) = self.client_format(a.format, a.ty) else { return };
        if a.level < 0 || a.level as usize >= max_size(target).1 {
            return self.error.set(GlError::InvalidValue);
        }
        let dims = target.dims();
        let size: [i32; 3] = std::array::from_fn(|k| if k < dims { a.size[k] } else { 1 });
        let offset: [i32; 3] = std::array::from_fn(|k| if k < dims { a.offset[k] } else { 0 });
        let slot = TextureObject::slot(face, a.level as usize);
        let Some(img) = self.bound(target).and_then(|o| o.level(slot)) else {
            return self.error.set(GlError::InvalidOperation);
        };
        if !box_fits(img, dims, offset, size) {
            return self.error.set(GlError::InvalidValue);
        }
        let bits = if let BaseFormat::Depth(bits) = img.base { Some(bits) } else { None };
        if bits.is_some() != (a.format == GL_DEPTH_COMPONENT) {
            return self.error.set(GlError::InvalidOperation);
        }
        let [w, h, d] = size.map(|n| n as usize);
        let base = bits.map_or(BaseFormat::Rgba, BaseFormat::Depth);
        let Some((texels, depth)) = self.unpack_image(data, [w, h, d], 0, target, format, ty, base) else {
            return self.error.set(GlError::InvalidOperation);
        };
        if let Some(obj) = self.bound_mut(target) {
            if let Some(Some(img)) = obj.levels.get_mut(slot) {
                write_box(img, offset, size, &texels, &depth);
            }
            if obj.params.generate_mipmap && slot == obj.params.levels[0].max(0) as usize {
                generate_mipmaps(obj, slot);
            }
        }
    }

    /// `glCopyTexImage1D` / `glCopyTexImage2D`: from the read buffer.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image(
        &mut self,
        target: u32,
        level: i32,
        internal: i32,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        border: i32,
    ) {
        compile!(self; |c| c.copy_tex_image(target, level, internal, x, y, w, h, border));
        if !self.outside_begin() {
            return;
        }
        let Some((t, _, false)) = self.image_target(target).filter(|i| i.0 != Target::Texture3D) else {
            return self.error.set(GlError::InvalidEnum);
        };
        // The numeric formats 1..4 are only for glTexImage (Mesa: GL_INVALID_ENUM).
        if (1..=4).contains(&internal) || BaseFormat::of_internal(internal).is_none() {
            return self.error.set(GlError::InvalidEnum);
        }
        let h = if t == Target::Texture1D { 1 } else { h };
        // Sizes glTexImage would refuse are refused before the read buffer is read.
        let max = MAX_TEXTURE_SIZE + 2 * border.clamp(0, 1);
        if w < 0 || h < 0 || w > max || h > max {
            return self.error.set(GlError::InvalidValue);
        }
        let depth = matches!(BaseFormat::of_internal(internal), Some(BaseFormat::Depth(_)));
        let Some((bytes, format, ty)) = self.with_read_framebuffer(|c| c.read_rect_for_copy(x, y, w, h, depth)) else {
            return;
        };
        let args = TexImageArgs {
            target,
            level,
            internal_format: internal,
            offset: [0; 3],
            size: [w, if t == Target::Texture1D { 1 } else { h }, 1],
            border,
            format,
            ty,
        };
        self.with_unpack(Default::default(), |c| c.tex_image(args, Some(&bytes)));
    }

    /// `glCopyTexSubImage1D` / `2D` / `3D`: into the texel box at `offset`
    /// (one slice deep).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image(&mut self, target: u32, level: i32, offset: [i32; 3], x: i32, y: i32, w: i32, h: i32) {
        compile!(self; |c| c.copy_tex_sub_image(target, level, offset, x, y, w, h));
        if !self.outside_begin() {
            return;
        }
        let Some((t, face, false)) = self.image_target(target) else {
            return self.error.set(GlError::InvalidEnum);
        };
        let h = if t == Target::Texture1D { 1 } else { h };
        if level < 0 || level as usize >= max_size(t).1 {
            return self.error.set(GlError::InvalidValue);
        }
        // The destination is checked before the read buffer is read, so a
        // huge rectangle costs nothing.
        let Some(img) = self.bound(t).and_then(|o| o.level(TextureObject::slot(face, level as usize))) else {
            return self.error.set(GlError::InvalidOperation);
        };
        if !box_fits(img, t.dims(), offset, [w, h, 1]) {
            return self.error.set(GlError::InvalidValue);
        }
        let depth_bits = if let BaseFormat::Depth(bits) = img.base { Some(bits) } else { None };
        if depth_bits.is_some() || self.state.pixel.transfer.is_identity() {
            // The texels straight from the read buffer: what uploading its
            // rectangle (as RGBA bytes or depth floats) would store, without
            // the client-memory round trip (a shadow map's 512² depth copy had
            // been a third of shadow_map.c's frame).
            let Some((texels, depth)) = self.with_read_framebuffer(|c| c.read_rect_as_texels(x, y, w, h, depth_bits))
            else {
                return;
            };
            self.fbo_flush();
            self.fbo_changed();
            let slot = TextureObject::slot(face, level as usize);
            if let Some(obj) = self.bound_mut(t) {
                if let Some(Some(img)) = obj.levels.get_mut(slot) {
                    write_box(img, offset, [w, h, 1], &texels, &depth);
                }
                if obj.params.generate_mipmap && slot == obj.params.levels[0].max(0) as usize {
                    generate_mipmaps(obj, slot);
                }
            }
            return;
        }
        let Some((bytes, format, ty)) = self.with_read_framebuffer(|c| c.read_rect_for_copy(x, y, w, h, false)) else {
            return;
        };
        let args = TexImageArgs { target, level, internal_format: 0, offset, size: [w, h, 1], border: 0, format, ty };
        self.with_unpack(Default::default(), |c| c.tex_sub_image(args, &bytes));
    }

    /// A rectangle of the read buffer as a texture stores it (the texels,
    /// and for a depth texture of `depth_bits` its values): what
    /// [`Context::read_rect_for_copy`] and unpacking that would give, with
    /// the depth scale and bias applied; colour only without pixel transfer.
    fn read_rect_as_texels(&self, x: i32, y: i32, w: i32, h: i32, depth_bits: Option<u8>) -> (Vec<[u8; 4]>, Vec<f32>) {
        let Some(bits) = depth_bits else {
            return (self.read_rect_rgba8(x, y, w, h), Vec::new());
        };
        let fb = &self.framebuffer;
        let [scale, bias] = self.state.pixel.transfer.depth;
        let (fw, fh) = (fb.width() as i64, fb.height() as i64);
        // The columns inside the window; the rest reads 0.
        let (first, end) = ((-(x as i64)).clamp(0, w as i64), (fw - x as i64).clamp(0, w as i64));
        let convert = |z: u32| {
            // As read_rect_for_copy's float, then depth_values' transfer and quantization.
            let value = (z as f64 / 16_777_215.0) as f32;
            quantize_depth((value * scale + bias).clamp(0.0, 1.0), bits)
        };
        let outside = convert(0);
        let mut depth = Vec::with_capacity((w.max(0) * h.max(0)) as usize);
        for row in 0..h as i64 {
            let gy = y as i64 + row;
            if gy < 0 || gy >= fh || first >= end {
                depth.extend(std::iter::repeat_n(outside, w.max(0) as usize));
                continue;
            }
            let start = fb.index((x as i64 + first) as usize, (fh - 1 - gy) as usize);
            let inside = &fb.depth[start..start + (end - first) as usize];
            depth.extend(std::iter::repeat_n(outside, first as usize));
            depth.extend(inside.iter().map(|&z| convert(z)));
            depth.extend(std::iter::repeat_n(outside, (w as i64 - end) as usize));
        }
        (depth.iter().map(|&z| depth_texel(z)).collect(), depth)
    }

    /// A rectangle of the read buffer as client data for a copy into a
    /// texture: RGBA bytes, or (for a depth texture) the depth buffer's values
    /// as floats; with the format and type to upload it as.
    fn read_rect_for_copy(&self, x: i32, y: i32, w: i32, h: i32, depth: bool) -> (Vec<u8>, u32, u32) {
        if !depth {
            let data = self.read_rect_rgba8(x, y, w, h);
            return (data.iter().flat_map(|p| *p).collect(), GL_RGBA, GL_UNSIGNED_BYTE);
        }
        let fb = &self.framebuffer;
        let mut out = Vec::with_capacity((w.max(0) * h.max(0)) as usize * 4);
        for row in 0..h {
            for col in 0..w {
                let (gx, gy) = (x + col, y + row);
                let inside = gx >= 0 && gy >= 0 && (gx as usize) < fb.width() && (gy as usize) < fb.height();
                let z = if inside { fb.depth[fb.index(gx as usize, fb.height() - 1 - gy as usize)] } else { 0 };
                out.extend_from_slice(&((z as f64 / 16_777_215.0) as f32).to_ne_bytes());
            }
        }
        (out, GL_DEPTH_COMPONENT, GL_FLOAT)
    }

    /// The read buffer's pixels of a rectangle (outside the window: zero), bottom row first.
    fn read_rect_rgba8(&self, x: i32, y: i32, w: i32, h: i32) -> Vec<[u8; 4]> {
        let fb = &self.framebuffer;
        let plane = fb.read_plane(self.state.raster.read_buffer.plane(fb.double_buffered()).unwrap_or(true));
        let mut out = Vec::with_capacity((w.max(0) * h.max(0)) as usize);
        for row in 0..h {
            for col in 0..w {
                let (gx, gy) = (x + col, y + row);
                let inside = gx >= 0 && gy >= 0 && (gx as usize) < fb.width() && (gy as usize) < fb.height();
                out.push(if inside { plane[fb.index(gx as usize, fb.height() - 1 - gy as usize)] } else { [0; 4] });
            }
        }
        out
    }

    /// Run `f` with `ps` as the pixel-store state (a list replays with the
    /// unpack state it was compiled under).
    /// The pixel-store state with its unpack side tight (alignment 1, no row
    /// length, skips or byte swapping), for the `Gl` trait's packed images:
    /// GLU hands them over so, as libGLU resets those modes around its uploads.
    pub(crate) fn tight_unpack(&self) -> crate::state::PixelStore {
        let mut ps = self.state.pixel_store;
        (ps.unpack_alignment, ps.unpack_row_length, ps.unpack_skip_rows, ps.unpack_skip_pixels) = (1, 0, 0, 0);
        ps.other_flags[2] = false; // GL_UNPACK_SWAP_BYTES
        (ps.images[2], ps.images[3]) = (0, 0); // GL_UNPACK_IMAGE_HEIGHT, _SKIP_IMAGES
        ps
    }

    pub(crate) fn with_unpack(&mut self, ps: crate::state::PixelStore, f: impl FnOnce(&mut Self)) {
        let saved = std::mem::replace(&mut self.state.pixel_store, ps);
        f(self);
        self.state.pixel_store = saved;
    }

    /// `glTexParameterfv` (the integer forms convert first).
    pub fn tex_parameter(&mut self, target: u32, pname: u32, values: &[f32]) {
        compile!(self, let values = values.to_vec(); |c| c.tex_parameter(target, pname, &values));
        if !self.outside_begin() {
            return;
        }
        let Some(t) = self.texture_target(target) else { return };
        let v0 = values.first().copied().unwrap_or(0.0);
        let as_enum = v0 as u32;
        // A rectangle takes no mipmap filter, no repeating wrap, no base level but 0.
        if t == Target::Rectangle {
            let refused = match pname {
                GL_TEXTURE_MIN_FILTER => !matches!(as_enum, GL_NEAREST | GL_LINEAR),
                GL_TEXTURE_WRAP_S | GL_TEXTURE_WRAP_T | GL_TEXTURE_WRAP_R => {
                    matches!(as_enum, GL_REPEAT | GL_MIRRORED_REPEAT)
                }
                _ => false,
            };
            if refused {
                return self.error.set(GlError::InvalidEnum);
            }
            if pname == GL_TEXTURE_BASE_LEVEL && v0 != 0.0 {
                return self.error.set(GlError::InvalidOperation);
            }
        }
        let Some(obj) = self.bound_mut(t) else { return };
        let p = &mut obj.params;
        let bad = match pname {
            GL_TEXTURE_MIN_FILTER => Filter::from_gl(as_enum).map(|f| p.min_filter = f).is_none(),
            GL_TEXTURE_MAG_FILTER => match Filter::from_gl(as_enum) {
                Some(f @ (Filter::Nearest | Filter::Linear)) => {
                    p.mag_filter = f;
                    false
                }
                _ => true,
            },
            GL_TEXTURE_WRAP_S => Wrap::from_gl(as_enum).map(|w| p.wrap[0] = w).is_none(),
            GL_TEXTURE_WRAP_T => Wrap::from_gl(as_enum).map(|w| p.wrap[1] = w).is_none(),
            GL_TEXTURE_WRAP_R => Wrap::from_gl(as_enum).map(|w| p.wrap[2] = w).is_none(),
            GL_TEXTURE_BORDER_COLOR => {
                if values.len() >= 4 {
                    p.border_color = [values[0], values[1], values[2], values[3]];
                }
                false
            }
            GL_TEXTURE_PRIORITY => {
                p.priority = v0.clamp(0.0, 1.0);
                false
            }
            GL_TEXTURE_MIN_LOD => {
                p.lod_range[0] = v0;
                false
            }
            GL_TEXTURE_MAX_LOD => {
                p.lod_range[1] = v0;
                false
            }
            GL_TEXTURE_BASE_LEVEL | GL_TEXTURE_MAX_LEVEL => {
                if v0 < 0.0 {
                    return self.error.set(GlError::InvalidValue);
                }
                p.levels[usize::from(pname == GL_TEXTURE_MAX_LEVEL)] = v0 as i32;
                false
            }
            GL_TEXTURE_LOD_BIAS => {
                p.lod_bias = v0;
                false
            }
            GL_GENERATE_MIPMAP => {
                p.generate_mipmap = v0 != 0.0;
                false
            }
            GL_TEXTURE_COMPARE_MODE => match as_enum {
                GL_NONE => {
                    p.compare = false;
                    false
                }
                GL_COMPARE_R_TO_TEXTURE => {
                    p.compare = true;
                    false
                }
                _ => true,
            },
            GL_TEXTURE_COMPARE_FUNC => {
                crate::state::enums::CompareFunc::try_from(as_enum).map(|f| p.compare_func = f).is_err()
            }
            GL_DEPTH_TEXTURE_MODE => {
                let mode = match as_enum {
                    GL_LUMINANCE => Some(BaseFormat::Luminance),
                    GL_INTENSITY => Some(BaseFormat::Intensity),
                    GL_ALPHA => Some(BaseFormat::Alpha),
                    _ => None,
                };
                mode.map(|m| p.depth_mode = m).is_none()
            }
            GL_TEXTURE_SWIZZLE_R..=GL_TEXTURE_SWIZZLE_A => crate::texture::Swizzle::from_gl(as_enum)
                .map(|s| p.swizzle[(pname - GL_TEXTURE_SWIZZLE_R) as usize] = s)
                .is_none(),
            GL_TEXTURE_SWIZZLE_RGBA => {
                let all: Option<Vec<_>> =
                    values.iter().take(4).map(|&v| crate::texture::Swizzle::from_gl(v as u32)).collect();
                match all {
                    Some(s) if s.len() == 4 => {
                        p.swizzle = [s[0], s[1], s[2], s[3]];
                        false
                    }
                    _ => true,
                }
            }
            _ => true,
        };
        if bad {
            self.error.set(GlError::InvalidEnum);
        }
    }

    /// `glGetTexParameterfv`.
    pub fn get_tex_parameter(&mut self, target: u32, pname: u32) -> Option<Vec<f32>> {
        if !self.outside_begin() {
            return None;
        }
        let t = self.texture_target(target)?;
        let p = self.bound(t)?.params;
        let e = |v: u32| vec![v as f32];
        Some(match pname {
            GL_TEXTURE_MIN_FILTER => e(p.min_filter.to_gl()),
            GL_TEXTURE_MAG_FILTER => e(p.mag_filter.to_gl()),
            GL_TEXTURE_WRAP_S => e(p.wrap[0].to_gl()),
            GL_TEXTURE_WRAP_T => e(p.wrap[1].to_gl()),
            GL_TEXTURE_WRAP_R => e(p.wrap[2].to_gl()),
            // Kept as given (and sampled so), read back clamped: Mesa clamps
            // the query while fragment colours are clamped, as they always
            // are in gerel's fixed-point buffers.
            GL_TEXTURE_BORDER_COLOR => p.border_color.map(|c| c.clamp(0.0, 1.0)).to_vec(),
            GL_TEXTURE_PRIORITY => vec![p.priority],
            GL_TEXTURE_RESIDENT => vec![1.0],
            GL_TEXTURE_MIN_LOD => vec![p.lod_range[0]],
            GL_TEXTURE_MAX_LOD => vec![p.lod_range[1]],
            GL_TEXTURE_BASE_LEVEL => vec![p.levels[0] as f32],
            GL_TEXTURE_MAX_LEVEL => vec![p.levels[1] as f32],
            GL_TEXTURE_LOD_BIAS => vec![p.lod_bias],
            GL_GENERATE_MIPMAP => vec![p.generate_mipmap as u8 as f32],
            GL_TEXTURE_COMPARE_MODE => e(if p.compare { GL_COMPARE_R_TO_TEXTURE } else { GL_NONE }),
            GL_TEXTURE_COMPARE_FUNC => e(p.compare_func as u32),
            GL_DEPTH_TEXTURE_MODE => e(p.depth_mode.to_gl()),
            GL_TEXTURE_SWIZZLE_R..=GL_TEXTURE_SWIZZLE_A => {
                e(p.swizzle[(pname - GL_TEXTURE_SWIZZLE_R) as usize].to_gl())
            }
            GL_TEXTURE_SWIZZLE_RGBA => p.swizzle.iter().map(|s| s.to_gl() as f32).collect(),
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        })
    }

    /// `glGetTexLevelParameteriv`.
    pub fn get_tex_level_parameter(&mut self, target: u32, level: i32, pname: u32) -> Option<i32> {
        if !self.outside_begin() {
            return None;
        }
        let (t, face, proxy) = self.image_target(target)?;
        if level < 0 || level as usize >= MAX_TEXTURE_LEVELS {
            self.error.set(GlError::InvalidValue);
            return None;
        }
        let slot = TextureObject::slot(face, level as usize);
        let img = if proxy {
            self.textures.proxies[t.index()].level(slot)
        } else {
            self.bound(t).and_then(|o| o.level(slot))
        };
        let sizes = img.map_or([0; 6], |i| i.base.sizes());
        Some(match pname {
            GL_TEXTURE_WIDTH => img.map_or(0, |i| i.width as i32 + 2 * i.border),
            GL_TEXTURE_HEIGHT => {
                img.map_or(0, |i| if t == Target::Texture1D { 1 } else { i.height as i32 + 2 * i.border })
            }
            GL_TEXTURE_BORDER => img.map_or(0, |i| i.border),
            GL_TEXTURE_INTERNAL_FORMAT => img.map_or(1, |i| i.internal_format),
            GL_TEXTURE_RED_SIZE => sizes[0],
            GL_TEXTURE_GREEN_SIZE => sizes[1],
            GL_TEXTURE_BLUE_SIZE => sizes[2],
            GL_TEXTURE_ALPHA_SIZE => sizes[3],
            GL_TEXTURE_LUMINANCE_SIZE => sizes[4],
            GL_TEXTURE_INTENSITY_SIZE => sizes[5],
            GL_TEXTURE_DEPTH_SIZE => {
                img.map_or(0, |i| if let BaseFormat::Depth(b) = i.base { crate::texture::depth_size(b) } else { 0 })
            }
            GL_TEXTURE_STENCIL_SIZE => img.map_or(0, |i| {
                let packed =
                    matches!(i.internal_format as u32, GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 | GL_DEPTH32F_STENCIL8);
                if packed { 8 } else { 0 }
            }),
            GL_TEXTURE_COMPRESSED => 0,
            GL_TEXTURE_DEPTH => {
                img.map_or(0, |i| if t == Target::Texture3D { i.slices as i32 + 2 * i.border } else { 1 })
            }
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        })
    }

    /// The image `glGetTexImage` reads (its errors raised: `INVALID_ENUM`
    /// for a target it does not take, `INVALID_VALUE` for a level out of range).
    fn image_to_read(&mut self, target: u32, level: i32) -> Option<&Image> {
        if !self.outside_begin() {
            return None;
        }
        self.fbo_flush();
        let Some((t, face, false)) = self.image_target(target) else {
            self.error.set(GlError::InvalidEnum);
            return None;
        };
        if level < 0 || level as usize >= MAX_TEXTURE_LEVELS {
            self.error.set(GlError::InvalidValue);
            return None;
        }
        self.bound(t).and_then(|o| o.level(TextureObject::slot(face, level as usize)))
    }

    /// `glGetTexImage` as RGBA8 of the level (bottom row first, slice after
    /// slice), with its width, height and depth.
    pub fn get_tex_image_rgba8(&mut self, target: u32, level: i32) -> Option<([usize; 3], Vec<[u8; 4]>)> {
        let img = self.image_to_read(target, level)?;
        // Read back as GL converts the base format to RGBA: luminance and
        // intensity into red only, missing alpha as 1.
        let base = img.base;
        let texels = img
            .texels
            .iter()
            .map(|&[r, g, b, a]| match base {
                BaseFormat::Luminance => [r, 0, 0, 255],
                BaseFormat::LuminanceAlpha => [r, 0, 0, a],
                BaseFormat::Intensity => [r, 0, 0, 255],
                BaseFormat::Alpha => [0, 0, 0, a],
                BaseFormat::Rgb => [r, g, b, 255],
                BaseFormat::Rgba | BaseFormat::Depth(_) => [r, g, b, a],
                BaseFormat::Red => [r, 0, 0, 255],
                BaseFormat::Rg => [r, g, 0, 255],
            })
            .collect();
        Some(([img.width, img.height, img.slices], texels))
    }

    /// A depth texture level's values (`GL_INVALID_OPERATION` for a colour one).
    pub fn get_tex_depth_image(&mut self, target: u32, level: i32) -> Option<(usize, usize, Vec<f32>)> {
        if self.image_to_read(target, level)?.depth.is_empty() {
            self.error.set(GlError::InvalidOperation);
            return None;
        }
        let img = self.image_to_read(target, level)?;
        Some((img.width, img.height, img.depth.clone()))
    }

    /// Whether a level's internal format is a packed depth-stencil one.
    pub fn tex_image_is_depth_stencil(&mut self, target: u32, level: i32) -> bool {
        self.image_to_read(target, level).is_some_and(|img| {
            matches!(img.internal_format as u32, GL_DEPTH_STENCIL | GL_DEPTH24_STENCIL8 | GL_DEPTH32F_STENCIL8)
        })
    }

    /// `glTexEnvfv` (`GL_TEXTURE_ENV` and `GL_TEXTURE_FILTER_CONTROL`).
    pub fn tex_env(&mut self, target: u32, pname: u32, values: &[f32]) {
        compile!(self, let values = values.to_vec(); |c| c.tex_env(target, pname, &values));
        if !self.outside_begin() {
            return;
        }
        let v0 = values.first().copied().unwrap_or(0.0);
        let e = v0 as u32;
        if target == GL_POINT_SPRITE {
            return self.coord_replace(pname, v0);
        }
        let env = &mut self.state.texture.unit_mut().env;
        let ok = match (target, pname) {
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => {
                env.lod_bias = v0;
                true
            }
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => EnvMode::from_gl(e).map(|m| env.mode = m).is_some(),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => {
                if values.len() >= 4 {
                    env.color = [values[0], values[1], values[2], values[3]];
                }
                true
            }
            (GL_TEXTURE_ENV, GL_COMBINE_RGB) => CombineFn::from_gl(e, true).map(|f| env.rgb.func = f).is_some(),
            (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => CombineFn::from_gl(e, false).map(|f| env.alpha.func = f).is_some(),
            (GL_TEXTURE_ENV, p @ (GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB)) => {
                Source::from_gl(e).map(|s| env.rgb.sources[(p - GL_SOURCE0_RGB) as usize] = s).is_some()
            }
            (GL_TEXTURE_ENV, p @ (GL_SOURCE0_ALPHA | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA)) => {
                Source::from_gl(e).map(|s| env.alpha.sources[(p - GL_SOURCE0_ALPHA) as usize] = s).is_some()
            }
            (GL_TEXTURE_ENV, p @ (GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB)) => {
                Operand::from_gl(e, true).map(|o| env.rgb.operands[(p - GL_OPERAND0_RGB) as usize] = o).is_some()
            }
            (GL_TEXTURE_ENV, p @ (GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA)) => {
                Operand::from_gl(e, false).map(|o| env.alpha.operands[(p - GL_OPERAND0_ALPHA) as usize] = o).is_some()
            }
            (GL_TEXTURE_ENV, GL_RGB_SCALE | GL_ALPHA_SCALE) => {
                if ![1.0, 2.0, 4.0].contains(&v0) {
                    return self.error.set(GlError::InvalidValue);
                }
                if pname == GL_RGB_SCALE {
                    env.rgb.scale = v0;
                } else {
                    env.alpha.scale = v0;
                }
                true
            }
            _ => false,
        };
        if !ok {
            self.error.set(GlError::InvalidEnum);
        }
    }

    /// `glTexEnv(GL_POINT_SPRITE, GL_COORD_REPLACE, v)` for the active unit,
    /// with Mesa's errors (the value must be `GL_TRUE` or `GL_FALSE`).
    fn coord_replace(&mut self, pname: u32, value: f32) {
        if pname != GL_COORD_REPLACE {
            return self.error.set(GlError::InvalidEnum);
        }
        let bit = 1u8 << self.state.texture.active;
        let replace = &mut self.state.raster.point_params.coord_replace;
        match value as i32 as u32 {
            GL_TRUE => *replace |= bit,
            GL_FALSE => *replace &= !bit,
            _ => self.error.set(GlError::InvalidValue),
        }
    }

    /// `glGetTexEnvfv`.
    pub fn get_tex_env(&mut self, target: u32, pname: u32) -> Option<Vec<f32>> {
        if !self.outside_begin() {
            return None;
        }
        let env = self.state.texture.unit().env;
        let e = |v: u32| vec![v as f32];
        let replacing = self.state.raster.point_params.coord_replace >> self.state.texture.active & 1;
        let v = match (target, pname) {
            (GL_POINT_SPRITE, GL_COORD_REPLACE) => e(replacing as u32),
            (GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS) => vec![env.lod_bias],
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE) => e(env.mode.to_gl()),
            (GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR) => env.color.to_vec(),
            (GL_TEXTURE_ENV, GL_COMBINE_RGB) => e(env.rgb.func.to_gl()),
            (GL_TEXTURE_ENV, GL_COMBINE_ALPHA) => e(env.alpha.func.to_gl()),
            (GL_TEXTURE_ENV, p @ (GL_SOURCE0_RGB | GL_SOURCE1_RGB | GL_SOURCE2_RGB)) => {
                e(env.rgb.sources[(p - GL_SOURCE0_RGB) as usize].to_gl())
            }
            (GL_TEXTURE_ENV, p @ (GL_SOURCE0_ALPHA | GL_SOURCE1_ALPHA | GL_SOURCE2_ALPHA)) => {
                e(env.alpha.sources[(p - GL_SOURCE0_ALPHA) as usize].to_gl())
            }
            (GL_TEXTURE_ENV, p @ (GL_OPERAND0_RGB | GL_OPERAND1_RGB | GL_OPERAND2_RGB)) => {
                e(env.rgb.operands[(p - GL_OPERAND0_RGB) as usize].to_gl())
            }
            (GL_TEXTURE_ENV, p @ (GL_OPERAND0_ALPHA | GL_OPERAND1_ALPHA | GL_OPERAND2_ALPHA)) => {
                e(env.alpha.operands[(p - GL_OPERAND0_ALPHA) as usize].to_gl())
            }
            (GL_TEXTURE_ENV, GL_RGB_SCALE) => vec![env.rgb.scale],
            (GL_TEXTURE_ENV, GL_ALPHA_SCALE) => vec![env.alpha.scale],
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        };
        Some(v)
    }

    /// `glTexGendv` (the float and integer forms convert first).
    pub fn tex_gen(&mut self, coord: u32, pname: u32, values: &[f64]) {
        compile!(self, let values = values.to_vec(); |c| c.tex_gen(coord, pname, &values));
        if !self.outside_begin() {
            return;
        }
        let k = match coord {
            GL_S => 0,
            GL_T => 1,
            GL_R => 2,
            GL_Q => 3,
            _ => return self.error.set(GlError::InvalidEnum),
        };
        let v = |i: usize| values.get(i).copied().unwrap_or(0.0) as f32;
        match pname {
            GL_TEXTURE_GEN_MODE => {
                let mode = TexGenMode::from_gl(v(0) as u32);
                let ok = match mode {
                    Some(TexGenMode::SphereMap) => k < 2,
                    Some(TexGenMode::NormalMap | TexGenMode::ReflectionMap) => k < 3,
                    Some(_) => true,
                    None => false,
                };
                match mode {
                    Some(m) if ok => self.state.texture.unit_mut().texgen[k].mode = m,
                    _ => self.error.set(GlError::InvalidEnum),
                }
            }
            GL_OBJECT_PLANE => self.state.texture.unit_mut().texgen[k].object_plane = [v(0), v(1), v(2), v(3)],
            GL_EYE_PLANE => {
                // Kept in eye space: the plane times the inverse modelview, now.
                let inverse = self.state.transform.modelview.top().inverse();
                let plane = crate::state::matrix::transform_vector([v(0), v(1), v(2), v(3)], &inverse);
                self.state.texture.unit_mut().texgen[k].eye_plane = plane;
            }
            _ => self.error.set(GlError::InvalidEnum),
        }
    }

    /// `glGetTexGendv`.
    pub fn get_tex_gen(&mut self, coord: u32, pname: u32) -> Option<Vec<f64>> {
        if !self.outside_begin() {
            return None;
        }
        let k = match coord {
            GL_S => 0,
            GL_T => 1,
            GL_R => 2,
            GL_Q => 3,
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        };
        let g = self.state.texture.unit().texgen[k];
        Some(match pname {
            GL_TEXTURE_GEN_MODE => vec![g.mode.to_gl() as f64],
            GL_OBJECT_PLANE => g.object_plane.iter().map(|&x| x as f64).collect(),
            GL_EYE_PLANE => g.eye_plane.iter().map(|&x| x as f64).collect(),
            _ => {
                self.error.set(GlError::InvalidEnum);
                return None;
            }
        })
    }

    /// The texture values of `glGet` (`None` when `pname` is not one).
    pub(super) fn texture_get(&self, pname: u32) -> Option<Vec<f64>> {
        let t = &self.state.texture;
        Some(match pname {
            GL_TEXTURE_BINDING_1D => vec![t.unit().bound[Target::Texture1D.index()] as f64],
            GL_TEXTURE_BINDING_2D => vec![t.unit().bound[Target::Texture2D.index()] as f64],
            GL_TEXTURE_BINDING_CUBE_MAP => vec![t.unit().bound[Target::CubeMap.index()] as f64],
            GL_TEXTURE_BINDING_3D => vec![t.unit().bound[Target::Texture3D.index()] as f64],
            GL_TEXTURE_BINDING_RECTANGLE => vec![t.unit().bound[Target::Rectangle.index()] as f64],
            GL_MAX_RECTANGLE_TEXTURE_SIZE => vec![MAX_TEXTURE_SIZE as f64],
            GL_MAX_3D_TEXTURE_SIZE => vec![MAX_3D_TEXTURE_SIZE as f64],
            GL_MAX_CUBE_MAP_TEXTURE_SIZE => vec![MAX_TEXTURE_SIZE as f64],
            GL_MAX_TEXTURE_SIZE => vec![MAX_TEXTURE_SIZE as f64],
            GL_MAX_TEXTURE_UNITS => vec![MAX_TEXTURE_UNITS as f64],
            GL_ACTIVE_TEXTURE => vec![(GL_TEXTURE0 + t.active as u32) as f64],
            GL_CLIENT_ACTIVE_TEXTURE => vec![(GL_TEXTURE0 + t.client_active as u32) as f64],
            GL_CURRENT_TEXTURE_COORDS => self.state.current.texcoord[t.active].iter().map(|&x| x as f64).collect(),
            _ => return None,
        })
    }
}

/// Texels after a border of width `border` is taken off.
fn stripped(size: i32, border: i32) -> usize {
    (size - 2 * border).max(0) as usize
}

/// A depth value stored in a `bits`-bit depth format, as sampled.
pub(crate) fn quantize_depth(d: f32, bits: u8) -> f32 {
    if bits == crate::texture::DEPTH_FLOAT32 {
        return d;
    }
    if bits >= 32 {
        let z = (d as f64 * u32::MAX as f64) as u32;
        return (z as f64 / u32::MAX as f64) as f32;
    }
    let max = ((1u32 << bits) - 1) as f32;
    let z = (d * max) as u32;
    z as f32 * (1.0 / max)
}

/// The 8-bit texel a depth image keeps beside its depth (for readback).
fn depth_texel(z: f32) -> [u8; 4] {
    let l = float_to_unorm8(z);
    [l, l, l, 255]
}

/// `part` after `all`: moved into it when `all` is empty.
fn append_moved<T>(all: &mut Vec<T>, mut part: Vec<T>) {
    if all.is_empty() {
        *all = part;
    } else {
        all.append(&mut part);
    }
}

/// The inner texels of a `w`×`h` image with a border (Mesa strips borders
/// for gallium); without one, the image as it is.
fn strip_border<T: Copy>(all: Vec<T>, w: usize, h: usize, border: usize, target: Target) -> Vec<T> {
    if border == 0 {
        return all;
    }
    let by = if target == Target::Texture1D { 0 } else { border };
    let mut out = Vec::with_capacity(w.saturating_sub(2 * border) * h.saturating_sub(2 * by));
    for y in by..h - by {
        out.extend_from_slice(&all[y * w + border..y * w + w - border]);
    }
    out
}

/// The largest image of a target (`GL_MAX_TEXTURE_SIZE` or
/// `GL_MAX_3D_TEXTURE_SIZE`) and its number of levels.
fn max_size(target: Target) -> (i32, usize) {
    match target {
        Target::Texture3D => (MAX_3D_TEXTURE_SIZE, MAX_3D_TEXTURE_SIZE.trailing_zeros() as usize + 1),
        // A rectangle has its one level (GL_MAX_RECTANGLE_TEXTURE_SIZE is GL_MAX_TEXTURE_SIZE).
        Target::Rectangle => (MAX_TEXTURE_SIZE, 1),
        _ => (MAX_TEXTURE_SIZE, MAX_TEXTURE_LEVELS),
    }
}

/// Whether a box of `size` texels at `offset` lies inside `img` (of a
/// target with `dims` dimensions): offsets count from the border's corner,
/// though the border itself is gone.
fn box_fits(img: &Image, dims: usize, offset: [i32; 3], size: [i32; 3]) -> bool {
    let extent = [img.width, img.height, img.slices];
    (0..3).all(|k| {
        let b = if k < dims { img.border } else { 0 };
        size[k] >= 0 && offset[k] >= -b && offset[k].saturating_add(size[k]) <= extent[k] as i32 + b
    })
}

/// Write a box of `size` texels at `offset` (border coordinates: the image
/// starts at 0) into `img`; `depth` holds its depth values for a depth image
/// (else empty).
fn write_box(img: &mut Image, offset: [i32; 3], size: [i32; 3], texels: &[[u8; 4]], depth: &[f32]) {
    let [w, h, d] = size.map(|n| n.max(0) as usize);
    // The columns of each row inside the image (the rest is the stripped border).
    let first = (-offset[0]).clamp(0, w as i32) as usize;
    let end = (img.width as i64 - offset[0] as i64).clamp(first as i64, w as i64) as usize;
    for slice in 0..d {
        let tz = offset[2] as i64 + slice as i64;
        for row in 0..h {
            let ty = offset[1] as i64 + row as i64;
            if tz < 0 || ty < 0 || tz as usize >= img.slices || ty as usize >= img.height {
                continue;
            }
            let from = (slice * h + row) * w;
            let at = (tz as usize * img.height + ty as usize) * img.width;
            let cols = first..end;
            let to = at.wrapping_add_signed(offset[0] as isize);
            let (Some(src), Some(dst)) = (
                texels.get(from + cols.start..from + cols.end),
                img.texels.get_mut(to.wrapping_add(cols.start)..to.wrapping_add(cols.end)),
            ) else {
                continue;
            };
            let base = img.base;
            dst.iter_mut().zip(src).for_each(|(t, &c)| *t = base.expand(c));
            if let (Some(src), Some(dst)) = (
                depth.get(from + cols.start..from + cols.end),
                img.depth.get_mut(to.wrapping_add(cols.start)..to.wrapping_add(cols.end)),
            ) {
                dst.copy_from_slice(src);
            }
        }
    }
}

/// `GL_GENERATE_MIPMAP`: each level from the one above. st/mesa generates
/// mipmaps with a blit that samples the level above bilinearly between each
/// 2×2 block (`util_gen_mipmap`): two of llvmpipe's 8-bit lerps at weight ½
/// (a 3D level: between two such slices, a third lerp).
pub(super) fn generate_mipmaps(obj: &mut TextureObject, base: usize) {
    let Some(mut prev) = obj.level(base).cloned() else { return };
    let mut level = base;
    while (prev.width > 1 || prev.height > 1 || prev.slices > 1) && level + 1 < MAX_TEXTURE_LEVELS {
        let (w, h, d) = ((prev.width / 2).max(1), (prev.height / 2).max(1), (prev.slices / 2).max(1));
        let mut texels = Vec::with_capacity(w * h * d);
        let pair = |i: usize, n: usize| [2 * i, (2 * i + 1).min(n - 1)];
        for z in 0..d {
            let sz = pair(z, prev.slices);
            for y in 0..h {
                let sy = pair(y, prev.height);
                for x in 0..w {
                    let sx = pair(x, prev.width);
                    let at = |xx: usize, yy: usize, zz: usize| prev.texels[(zz * prev.height + yy) * prev.width + xx];
                    let square = |zz: usize, k: usize| {
                        let top = lerp8(128, at(sx[0], sy[0], zz)[k], at(sx[1], sy[0], zz)[k]);
                        let bottom = lerp8(128, at(sx[0], sy[1], zz)[k], at(sx[1], sy[1], zz)[k]);
                        lerp8(128, top, bottom)
                    };
                    texels.push(std::array::from_fn(|k| {
                        if prev.slices == 1 { square(0, k) } else { lerp8(128, square(sz[0], k), square(sz[1], k)) }
                    }));
                }
            }
        }
        // Depth levels (2D only): the mean of each 2×2 block.
        let depth = if prev.depth.is_empty() {
            Vec::new()
        } else {
            let at = |xx: usize, yy: usize| prev.depth[yy.min(prev.height - 1) * prev.width + xx.min(prev.width - 1)];
            (0..h)
                .flat_map(|y| (0..w).map(move |x| (x, y)))
                .map(|(x, y)| {
                    (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1)) * 0.25
                })
                .collect()
        };
        let next = Image { width: w, height: h, slices: d, texels, depth, ..prev.clone() };
        level += 1;
        obj.set_level(level, next.clone());
        prev = next;
    }
}

/// Whether an image of `count` texels can be stored now: the bytes its
/// unpacking holds at once (the RGBA8 texels, depth values for a depth
/// format, 16-byte float colours through a pixel transfer that is not the
/// identity, a third more for mipmaps) are tried before anything is
/// unpacked, so that an image too large for the memory left gives
/// `GL_OUT_OF_MEMORY`, as Mesa does, instead of aborting the program (a loop
/// of 4096² images under a 3 GiB address-space limit had ended in SIGABRT
/// at the 38th).
fn storage_fits(count: usize, depth_format: bool, plain_transfer: bool) -> bool {
    let per_texel = 4 + if depth_format { 4 } else { 0 } + if plain_transfer { 0 } else { 16 };
    crate::context::can_allocate(count.checked_mul(per_texel).and_then(|b| b.checked_add(b / 3)))
}
