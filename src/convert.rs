//! Integer-to-float conversions of GL 1.x (as Mesa's `macros.h` defines them).

/// Signed byte to [-1, 1]: `(2b + 1) / 255`.
pub fn byte_to_float(b: i8) -> f32 {
    (2.0 * b as f32 + 1.0) * (1.0 / 255.0)
}
/// Unsigned byte to [0, 1].
pub fn ubyte_to_float(b: u8) -> f32 {
    b as f32 / 255.0
}
/// Signed short to [-1, 1]: `(2s + 1) / 65535`.
pub fn short_to_float(s: i16) -> f32 {
    (2.0 * s as f32 + 1.0) * (1.0 / 65535.0)
}
/// Unsigned short to [0, 1].
pub fn ushort_to_float(s: u16) -> f32 {
    s as f32 * (1.0 / 65535.0)
}
/// Signed int to [-1, 1]: `(2i + 1) / (2³² - 1)` in double.
pub fn int_to_float(i: i32) -> f32 {
    ((2.0 * i as f64 + 1.0) * (1.0 / 4294967295.0)) as f32
}
/// Unsigned int to [0, 1].
pub fn uint_to_float(u: u32) -> f32 {
    (u as f64 * (1.0 / 4294967295.0)) as f32
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn ends_map_to_ends() {
        assert_eq!(ubyte_to_float(255), 1.0);
        assert_eq!(byte_to_float(127), 1.0);
        assert_eq!(byte_to_float(-128), -1.0);
        assert_eq!(ushort_to_float(65535), 1.0);
        assert_eq!(uint_to_float(u32::MAX), 1.0);
        assert_eq!(int_to_float(i32::MIN), -1.0);
    }
}
