//! Reference renderers.
