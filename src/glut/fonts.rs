//! GLUT's fonts as freeglut 3.4 draws them (`fg_font.c`): seven bitmap fonts
//! drawn with `glBitmap` and two stroke fonts drawn as line strips, the glyphs
//! freeglut's own (`font_data.rs`, generated from the
//! system's libglut), so the pixels are freeglut's.
//!
//! Characters outside a font draw nothing and measure 0, as freeglut's checks
//! make them; freeglut also ends the program when called before `glutInit`,
//! which gerel does not (the calls draw into whatever context is current).

use super::font_data::{
    FIXED_8_BY_13, FIXED_9_BY_15, HELVETICA_10, HELVETICA_12, HELVETICA_18, MONO_ROMAN, ROMAN, TIMES_ROMAN_10,
    TIMES_ROMAN_24,
};
use crate::gl::Gl;
use crate::state::enums::PrimitiveMode;

/// A bitmap font: every character a `glBitmap` of the font's height.
pub struct BitmapFont {
    /// The X11 font it was made from.
    pub name: &'static str,
    /// Rows of every glyph, and the line advance of `glutBitmapString`.
    pub height: i32,
    /// `glBitmap`'s `xorig`, `yorig`: the baseline's place in the glyph.
    pub origin: [f32; 2],
    /// Where each of the 256 characters' faces starts in `faces`.
    pub offsets: [u32; 256],
    /// The faces: each its width in pixels (also its advance), then `height`
    /// rows of `ceil(width / 8)` bytes, bottom row first, most significant bit
    /// leftmost.
    pub faces: &'static [u8],
}

impl BitmapFont {
    /// The face of `c`: its width, then its rows.
    fn face(&self, c: u8) -> (u8, &'static [u8]) {
        let at = self.offsets[c as usize] as usize;
        let width = self.faces[at];
        let len = (width as usize).div_ceil(8) * self.height as usize;
        (width, &self.faces[at + 1..at + 1 + len])
    }

    /// `glBitmap` of one face, moving the raster position by its width.
    fn draw(&self, gl: &mut dyn Gl, c: u8) {
        let (width, rows) = self.face(c);
        gl.bitmap(width as i32, self.height, self.origin, [width as f32, 0.0], rows);
    }
}

/// A stroke font: every character line strips in units of the font's height.
pub struct StrokeFont {
    /// freeglut's name for it.
    pub name: &'static str,
    /// The line advance of `glutStrokeString` (also `glutStrokeHeight`).
    pub height: f32,
    /// The characters, by code (`None`: the font has no such character).
    pub characters: &'static [Option<StrokeChar>],
}

/// One stroke character.
pub struct StrokeChar {
    /// Its advance along x.
    pub right: f32,
    /// Its line strips, each a list of (x, y) vertices.
    pub strips: &'static [&'static [[f32; 2]]],
}

impl StrokeFont {
    fn character(&self, c: i32) -> Option<&'static StrokeChar> {
        usize::try_from(c).ok().and_then(|c| self.characters.get(c)).and_then(Option::as_ref)
    }
}

impl StrokeChar {
    /// Its strips as `GL_LINE_STRIP`s, and with `join_dots` (freeglut's
    /// `GLUT_STROKE_FONT_DRAW_JOIN_DOTS`) each strip's vertices as points too.
    fn draw(&self, gl: &mut dyn Gl, join_dots: bool) {
        for strip in self.strips {
            gl.begin(PrimitiveMode::LineStrip);
            for &[x, y] in strip.iter() {
                gl.vertex2(x, y);
            }
            gl.end();
            if join_dots {
                gl.begin(PrimitiveMode::Points);
                for &[x, y] in strip.iter() {
                    gl.vertex2(x, y);
                }
                gl.end();
            }
        }
    }
}

/// freeglut's menu font (`fgState.MenuFont`): Helvetica 18.
pub const MENU_FONT: &BitmapFont = &HELVETICA_18;

/// The fonts by freeglut's numbering (the small-integer handles of its
/// Windows headers and of original GLUT's: `GLUT_STROKE_ROMAN` is 0).
#[derive(Clone, Copy)]
pub enum Font {
    /// One of the seven bitmap fonts.
    Bitmap(&'static BitmapFont),
    /// One of the two stroke fonts.
    Stroke(&'static StrokeFont),
}

/// The font of handle number `id` (0 to 8), as freeglut's headers number them.
pub fn by_number(id: usize) -> Option<Font> {
    Some(match id {
        0 => Font::Stroke(&ROMAN),
        1 => Font::Stroke(&MONO_ROMAN),
        2 => Font::Bitmap(&FIXED_9_BY_15),
        3 => Font::Bitmap(&FIXED_8_BY_13),
        4 => Font::Bitmap(&TIMES_ROMAN_10),
        5 => Font::Bitmap(&TIMES_ROMAN_24),
        6 => Font::Bitmap(&HELVETICA_10),
        7 => Font::Bitmap(&HELVETICA_12),
        8 => Font::Bitmap(&HELVETICA_18),
        _ => return None,
    })
}

/// The names of the font handles' data symbols, in [`by_number`]'s order:
/// freeglut's Unix headers make `GLUT_BITMAP_9_BY_15` `&glutBitmap9By15`.
pub const SYMBOLS: [&std::ffi::CStr; 9] = [
    c"glutStrokeRoman",
    c"glutStrokeMonoRoman",
    c"glutBitmap9By15",
    c"glutBitmap8By13",
    c"glutBitmapTimesRoman10",
    c"glutBitmapTimesRoman24",
    c"glutBitmapHelvetica10",
    c"glutBitmapHelvetica12",
    c"glutBitmapHelvetica18",
];

/// The font a GLUT font handle names: a small number (freeglut's Windows
/// headers, original GLUT's), the address of one of the library's own
/// [`SYMBOLS`] (`own`), or that symbol's address as the dynamic linker binds it
/// — a program built without `-fPIE` has its own copy of each variable it
/// names and passes that copy's address.
pub fn resolve(handle: *const std::ffi::c_void, own: &[usize; 9]) -> Option<Font> {
    static BOUND: std::sync::OnceLock<[usize; 9]> = std::sync::OnceLock::new();
    let addr = handle as usize;
    if addr < SYMBOLS.len() {
        return by_number(addr);
    }
    let bound = BOUND.get_or_init(|| {
        // SAFETY: dlsym with RTLD_DEFAULT and a NUL-terminated name only looks
        // the name up.
        SYMBOLS.map(|name| unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr()) } as usize)
    });
    (0..SYMBOLS.len()).find(|&i| own[i] == addr || bound[i] == addr).and_then(by_number)
}

/// `glutBitmapCharacter`: characters 1 to 255.
pub fn bitmap_character(gl: &mut dyn Gl, font: &BitmapFont, character: i32) {
    if let Ok(c @ 1..=255) = u8::try_from(character) {
        font.draw(gl, c);
    }
}

/// `glutBitmapString`: a newline moves the raster position back to where the
/// line began and down by the font's height.
pub fn bitmap_string(gl: &mut dyn Gl, font: &BitmapFont, text: &[u8]) {
    let mut x = 0.0f32;
    for &c in text {
        if c == b'\n' {
            gl.bitmap(0, 0, [0.0, 0.0], [-x, -font.height as f32], &[]);
            x = 0.0;
        } else {
            font.draw(gl, c);
            x += font.face(c).0 as f32;
        }
    }
}

/// `glutBitmapWidth`: the advance of characters 1 to 255, else 0.
pub fn bitmap_width(font: &BitmapFont, character: i32) -> i32 {
    match u8::try_from(character) {
        Ok(c @ 1..=255) => font.face(c).0 as i32,
        _ => 0,
    }
}

/// `glutBitmapLength`: the widest line of `text`, in pixels.
pub fn bitmap_length(font: &BitmapFont, text: &[u8]) -> i32 {
    widest_line(text, |c| Some(font.face(c).0 as i32), 0, |a, b| a + b, |a, b| a.max(b))
}

/// `glutStrokeCharacter`: the character's strips, then a `glTranslatef` by
/// its advance. Codes the font lacks draw nothing and do not move.
pub fn stroke_character(gl: &mut dyn Gl, font: &StrokeFont, character: i32, join_dots: bool) {
    if let Some(ch) = font.character(character) {
        ch.draw(gl, join_dots);
        gl.translate(ch.right, 0.0, 0.0);
    }
}

/// `glutStrokeString`: a newline translates back by the line's advance and
/// down by the font's height. freeglut draws no join dots here.
pub fn stroke_string(gl: &mut dyn Gl, font: &StrokeFont, text: &[u8]) {
    let mut length = 0.0f32;
    // freeglut skips bytes past the font's characters before it looks for a newline.
    for &c in text.iter().filter(|&&c| (c as usize) < font.characters.len()) {
        if c == b'\n' {
            gl.translate(-length, -font.height, 0.0);
            length = 0.0;
        } else if let Some(ch) = font.character(c as i32) {
            ch.draw(gl, false);
            length += ch.right;
            gl.translate(ch.right, 0.0, 0.0);
        }
    }
}

/// `glutStrokeWidthf`: the character's advance (0 for one the font lacks).
pub fn stroke_width(font: &StrokeFont, character: i32) -> f32 {
    font.character(character).map_or(0.0, |ch| ch.right)
}

/// `glutStrokeLengthf`: the widest line of `text`, in the font's units.
pub fn stroke_length(font: &StrokeFont, text: &[u8]) -> f32 {
    let known = |c: u8| (c as usize) < font.characters.len();
    let advance = |c: u8| known(c).then(|| font.character(c as i32).map_or(0.0, |ch| ch.right));
    widest_line(text, advance, 0.0, |a, b| a + b, |a: f32, b| if a < b { b } else { a })
}

/// The widest of `text`'s lines, each the sum of its characters' advances
/// (`advance` is `None` for a byte the font skips, newline included).
fn widest_line<T: Copy>(
    text: &[u8],
    advance: impl Fn(u8) -> Option<T>,
    zero: T,
    add: impl Fn(T, T) -> T,
    max: impl Fn(T, T) -> T,
) -> T {
    let (mut widest, mut line) = (zero, zero);
    for &c in text {
        if c == b'\n' {
            if advance(c).is_some() {
                widest = max(widest, line);
                line = zero;
            }
        } else if let Some(a) = advance(c) {
            line = add(line, a);
        }
    }
    max(widest, line)
}

/// `glutStrokeWidth`, `glutStrokeLength`: freeglut rounds the float by adding
/// a half and truncating.
pub fn rounded(v: f32) -> i32 {
    (v + 0.5) as i32
}

/// Hex digits to bytes, at compile time (the glyph tables are written as hex).
pub const fn unhex<const N: usize>(hex: &str) -> [u8; N] {
    const fn digit(d: u8) -> u8 {
        match d {
            b'0'..=b'9' => d - b'0',
            b'a'..=b'f' => d - b'a' + 10,
            _ => panic!("not a lower-case hex digit"),
        }
    }
    let hex = hex.as_bytes();
    assert!(hex.len() == 2 * N, "hex text of the wrong length");
    let mut out = [0u8; N];
    let mut i = 0;
    while i < N {
        out[i] = digit(hex[2 * i]) << 4 | digit(hex[2 * i + 1]);
        i += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_face_lies_inside_its_table() {
        for id in 0..=8 {
            if let Some(Font::Bitmap(f)) = by_number(id) {
                for c in 0..=255u8 {
                    let (width, rows) = f.face(c);
                    assert_eq!(rows.len(), (width as usize).div_ceil(8) * f.height as usize, "{} {c}", f.name);
                }
                let (w, rows) = f.face(255);
                let end = f.offsets[255] as usize + 1 + rows.len();
                assert_eq!(end, f.faces.len(), "{}: faces end with character 255 ({w} wide)", f.name);
            }
        }
    }

    #[test]
    fn lengths_measure_the_widest_line() {
        let f = &FIXED_9_BY_15;
        assert_eq!(bitmap_length(f, b"ab\nabcd\nc"), 4 * 9);
        assert_eq!(bitmap_length(f, b""), 0);
        assert_eq!(bitmap_width(f, 0), 0);
        assert_eq!(bitmap_width(f, 256), 0);
        let r = &ROMAN;
        let (a, b) = (stroke_width(r, b'a' as i32), stroke_width(r, b'b' as i32));
        assert_eq!(stroke_length(r, b"a\nab"), a + b);
        // Bytes beyond the font's 128 characters are skipped.
        assert_eq!(stroke_length(r, &[b'a', 200]), a);
        assert_eq!(rounded(104.762), 105);
    }
}
