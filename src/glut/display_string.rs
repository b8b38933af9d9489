//! `glutInitDisplayString`, as freeglut 3.4 reads the string: tokens
//! separated by blanks or tabs, each compared by its name before any of
//! `=<>~!` (the comparison and the number after it are ignored) against
//! freeglut's token list in order, the *first* whose start matches winning —
//! so `acc` finds `acca` (which sets nothing) before `acc`, `d` finds
//! `depth` and a bare `>=16` finds `alpha`, as on freeglut. The result
//! replaces the display mode.

use super::consts::*;

/// freeglut's tokens, in its order (`Tokens` in `fg_init.c`), with the mode
/// bits each sets (most set none).
const TOKENS: [(&str, u32); 37] = [
    ("alpha", GLUT_ALPHA),
    ("acca", 0),
    ("acc", GLUT_ACCUM),
    ("blue", 0),
    ("buffer", 0),
    ("conformant", 0),
    ("depth", GLUT_DEPTH),
    ("double", GLUT_DOUBLE),
    ("green", 0),
    ("index", GLUT_INDEX),
    ("num", 0),
    ("red", 0),
    ("rgba", GLUT_RGBA),
    ("rgb", GLUT_RGB),
    ("luminance", GLUT_LUMINANCE),
    ("stencil", GLUT_STENCIL),
    ("single", GLUT_SINGLE),
    ("stereo", GLUT_STEREO),
    ("samples", GLUT_MULTISAMPLE),
    ("slow", 0),
    ("win32pdf", 0),
    ("win32pfd", 0),
    ("xvisual", 0),
    ("xstaticgray", 0),
    ("xgrayscale", 0),
    ("xstaticcolor", 0),
    ("xpseudocolor", 0),
    ("xtruecolor", 0),
    ("xdirectcolor", 0),
    ("xstaticgrey", 0),
    ("xgreyscale", 0),
    ("xstaticcolour", 0),
    ("xpseudocolour", 0),
    ("xtruecolour", 0),
    ("xdirectcolour", 0),
    ("borderless", GLUT_BORDERLESS),
    ("aux", GLUT_AUX),
];

/// The display mode `text` asks for, and the tokens freeglut does not
/// recognise (it warns about each and goes on).
pub fn parse(text: &[u8]) -> (u32, Vec<String>) {
    let mut mode = 0;
    let mut unknown = Vec::new();
    for token in text.split(|&b| b == b' ' || b == b'\t').filter(|t| !t.is_empty()) {
        let name_len = token.iter().position(|b| b"=<>~!".contains(b)).unwrap_or(token.len());
        // `strncmp(token, name, name_len) == 0`: the token's name is a prefix
        // of the listed name (or equal), compared up to a NUL of either.
        let name = &token[..name_len];
        match TOKENS.iter().find(|(listed, _)| strncmp_equal(name, listed.as_bytes())) {
            Some(&(_, bits)) => mode |= bits,
            None => unknown.push(String::from_utf8_lossy(token).into_owned()),
        }
    }
    (mode, unknown)
}

/// C's `strncmp(a, b, a.len()) == 0`, where `b` ends at its length as at a NUL.
fn strncmp_equal(a: &[u8], b: &[u8]) -> bool {
    a.len() <= b.len() && b.starts_with(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn freeglut_reads_the_usual_strings() {
        assert_eq!(parse(b"rgb double depth").0, GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
        assert_eq!(
            parse(b"rgba\tdouble depth>=16 stencil~4 samples=4").0,
            GLUT_DOUBLE | GLUT_DEPTH | GLUT_STENCIL | GLUT_MULTISAMPLE
        );
        assert_eq!(parse(b"  single   alpha ").0, GLUT_ALPHA);
    }

    #[test]
    fn the_first_listed_name_a_token_starts_wins() {
        assert_eq!(parse(b"acc").0, 0); // `acca` comes first and sets nothing
        assert_eq!(parse(b"d").0, GLUT_DEPTH);
        assert_eq!(parse(b"do").0, GLUT_DOUBLE);
        assert_eq!(parse(b">=16").0, GLUT_ALPHA); // an empty name matches the first
        assert_eq!(parse(b"s").0, GLUT_STENCIL);
    }

    #[test]
    fn unknown_tokens_are_reported_and_skipped() {
        let (mode, unknown) = parse(b"double rgbx depthy");
        assert_eq!(mode, GLUT_DOUBLE);
        assert_eq!(unknown, ["rgbx", "depthy"]);
        assert_eq!(parse(b"").0, 0);
    }
}
