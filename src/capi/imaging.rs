//! The imaging subset of OpenGL 1.2 (`GL_ARB_imaging`: colour tables,
//! convolution, histogram, minmax) as Mesa 22 has it: every entry point
//! exists, under its EXT and SGI names too, and none is implemented — Mesa
//! dispatches each to its no-op handler, which records
//! `GL_INVALID_OPERATION` (inside `glBegin` and while compiling a display
//! list as well: nothing is compiled) and writes nothing back; the extension
//! is not in the extension string, and the subset's enables, queries, matrix
//! mode and pixel-transfer names are `GL_INVALID_ENUM` as in Mesa. The
//! subset's blend calls (`glBlendColor`, `glBlendEquation`) are GL 1.4's and
//! live with the other fragment state. Checked against OSMesa by
//! `tests/c/imaging_check.c`. (Written out: cbindgen reads no macros.)
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments, missing_docs)]

use super::with_current;
use crate::consts::*;
use crate::state::error::GlError;
use std::ffi::c_void;

/// What Mesa's no-op dispatch does for a command it does not implement.
fn not_implemented() {
    with_current((), |c| c.record_error(GlError::InvalidOperation));
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTable(
    _target: GLenum,
    _internalformat: GLenum,
    _width: GLsizei,
    _format: GLenum,
    _type_: GLenum,
    _table: *const c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorSubTable(
    _target: GLenum,
    _start: GLsizei,
    _count: GLsizei,
    _format: GLenum,
    _type_: GLenum,
    _data: *const c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameterfv(_target: GLenum, _pname: GLenum, _params: *const GLfloat) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameteriv(_target: GLenum, _pname: GLenum, _params: *const GLint) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorTable(_target: GLenum, _internalformat: GLenum, _x: GLint, _y: GLint, _width: GLsizei) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorSubTable(_target: GLenum, _start: GLsizei, _x: GLint, _y: GLint, _width: GLsizei) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTable(_target: GLenum, _format: GLenum, _type_: GLenum, _table: *mut c_void) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameterfv(_target: GLenum, _pname: GLenum, _params: *mut GLfloat) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameteriv(_target: GLenum, _pname: GLenum, _params: *mut GLint) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter1D(
    _target: GLenum,
    _internalformat: GLenum,
    _width: GLsizei,
    _format: GLenum,
    _type_: GLenum,
    _image: *const c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter2D(
    _target: GLenum,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _format: GLenum,
    _type_: GLenum,
    _image: *const c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterf(_target: GLenum, _pname: GLenum, _params: GLfloat) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterfv(_target: GLenum, _pname: GLenum, _params: *const GLfloat) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameteri(_target: GLenum, _pname: GLenum, _params: GLint) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameteriv(_target: GLenum, _pname: GLenum, _params: *const GLint) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter1D(
    _target: GLenum,
    _internalformat: GLenum,
    _x: GLint,
    _y: GLint,
    _width: GLsizei,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter2D(
    _target: GLenum,
    _internalformat: GLenum,
    _x: GLint,
    _y: GLint,
    _width: GLsizei,
    _height: GLsizei,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionFilter(_target: GLenum, _format: GLenum, _type_: GLenum, _image: *mut c_void) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameterfv(_target: GLenum, _pname: GLenum, _params: *mut GLfloat) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameteriv(_target: GLenum, _pname: GLenum, _params: *mut GLint) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glSeparableFilter2D(
    _target: GLenum,
    _internalformat: GLenum,
    _width: GLsizei,
    _height: GLsizei,
    _format: GLenum,
    _type_: GLenum,
    _row: *const c_void,
    _column: *const c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetSeparableFilter(
    _target: GLenum,
    _format: GLenum,
    _type_: GLenum,
    _row: *mut c_void,
    _column: *mut c_void,
    _span: *mut c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glHistogram(_target: GLenum, _width: GLsizei, _internalformat: GLenum, _sink: GLboolean) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetHistogram(_target: GLenum) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogram(
    _target: GLenum,
    _reset: GLboolean,
    _format: GLenum,
    _type_: GLenum,
    _values: *mut c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameterfv(_target: GLenum, _pname: GLenum, _params: *mut GLfloat) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameteriv(_target: GLenum, _pname: GLenum, _params: *mut GLint) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glMinmax(_target: GLenum, _internalformat: GLenum, _sink: GLboolean) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetMinmax(_target: GLenum) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmax(
    _target: GLenum,
    _reset: GLboolean,
    _format: GLenum,
    _type_: GLenum,
    _values: *mut c_void,
) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameterfv(_target: GLenum, _pname: GLenum, _params: *mut GLfloat) {
    not_implemented();
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameteriv(_target: GLenum, _pname: GLenum, _params: *mut GLint) {
    not_implemented();
}

// Under the names of the extensions they came from (EXT_color_subtable,
// EXT_convolution, EXT_histogram, EXT_paletted_texture, SGI_color_table).

#[unsafe(no_mangle)]
pub extern "C" fn glColorSubTableEXT(
    target: GLenum,
    start: GLsizei,
    count: GLsizei,
    format: GLenum,
    type_: GLenum,
    data: *const c_void,
) {
    glColorSubTable(target, start, count, format, type_, data)
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableEXT(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    table: *const c_void,
) {
    glColorTable(target, internalformat, width, format, type_, table)
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter1DEXT(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    image: *const c_void,
) {
    glConvolutionFilter1D(target, internalformat, width, format, type_, image)
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionFilter2DEXT(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    image: *const c_void,
) {
    glConvolutionFilter2D(target, internalformat, width, height, format, type_, image)
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterfEXT(target: GLenum, pname: GLenum, params: GLfloat) {
    glConvolutionParameterf(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterfvEXT(target: GLenum, pname: GLenum, params: *const GLfloat) {
    glConvolutionParameterfv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameteriEXT(target: GLenum, pname: GLenum, params: GLint) {
    glConvolutionParameteri(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glConvolutionParameterivEXT(target: GLenum, pname: GLenum, params: *const GLint) {
    glConvolutionParameteriv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorSubTableEXT(target: GLenum, start: GLsizei, x: GLint, y: GLint, width: GLsizei) {
    glCopyColorSubTable(target, start, x, y, width)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter1DEXT(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
) {
    glCopyConvolutionFilter1D(target, internalformat, x, y, width)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyConvolutionFilter2DEXT(
    target: GLenum,
    internalformat: GLenum,
    x: GLint,
    y: GLint,
    width: GLsizei,
    height: GLsizei,
) {
    glCopyConvolutionFilter2D(target, internalformat, x, y, width, height)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableEXT(target: GLenum, format: GLenum, type_: GLenum, table: *mut c_void) {
    glGetColorTable(target, format, type_, table)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameterfvEXT(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    glGetColorTableParameterfv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameterivEXT(target: GLenum, pname: GLenum, params: *mut GLint) {
    glGetColorTableParameteriv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionFilterEXT(target: GLenum, format: GLenum, type_: GLenum, image: *mut c_void) {
    glGetConvolutionFilter(target, format, type_, image)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameterfvEXT(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    glGetConvolutionParameterfv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetConvolutionParameterivEXT(target: GLenum, pname: GLenum, params: *mut GLint) {
    glGetConvolutionParameteriv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramEXT(
    target: GLenum,
    reset: GLboolean,
    format: GLenum,
    type_: GLenum,
    values: *mut c_void,
) {
    glGetHistogram(target, reset, format, type_, values)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameterfvEXT(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    glGetHistogramParameterfv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetHistogramParameterivEXT(target: GLenum, pname: GLenum, params: *mut GLint) {
    glGetHistogramParameteriv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxEXT(target: GLenum, reset: GLboolean, format: GLenum, type_: GLenum, values: *mut c_void) {
    glGetMinmax(target, reset, format, type_, values)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameterfvEXT(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    glGetMinmaxParameterfv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetMinmaxParameterivEXT(target: GLenum, pname: GLenum, params: *mut GLint) {
    glGetMinmaxParameteriv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetSeparableFilterEXT(
    target: GLenum,
    format: GLenum,
    type_: GLenum,
    row: *mut c_void,
    column: *mut c_void,
    span: *mut c_void,
) {
    glGetSeparableFilter(target, format, type_, row, column, span)
}

#[unsafe(no_mangle)]
pub extern "C" fn glHistogramEXT(target: GLenum, width: GLsizei, internalformat: GLenum, sink: GLboolean) {
    glHistogram(target, width, internalformat, sink)
}

#[unsafe(no_mangle)]
pub extern "C" fn glMinmaxEXT(target: GLenum, internalformat: GLenum, sink: GLboolean) {
    glMinmax(target, internalformat, sink)
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetHistogramEXT(target: GLenum) {
    glResetHistogram(target)
}

#[unsafe(no_mangle)]
pub extern "C" fn glResetMinmaxEXT(target: GLenum) {
    glResetMinmax(target)
}

#[unsafe(no_mangle)]
pub extern "C" fn glSeparableFilter2DEXT(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    type_: GLenum,
    row: *const c_void,
    column: *const c_void,
) {
    glSeparableFilter2D(target, internalformat, width, height, format, type_, row, column)
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableSGI(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    format: GLenum,
    type_: GLenum,
    table: *const c_void,
) {
    glColorTable(target, internalformat, width, format, type_, table)
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameterfvSGI(target: GLenum, pname: GLenum, params: *const GLfloat) {
    glColorTableParameterfv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glColorTableParameterivSGI(target: GLenum, pname: GLenum, params: *const GLint) {
    glColorTableParameteriv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glCopyColorTableSGI(target: GLenum, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei) {
    glCopyColorTable(target, internalformat, x, y, width)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableSGI(target: GLenum, format: GLenum, type_: GLenum, table: *mut c_void) {
    glGetColorTable(target, format, type_, table)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameterfvSGI(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    glGetColorTableParameterfv(target, pname, params)
}

#[unsafe(no_mangle)]
pub extern "C" fn glGetColorTableParameterivSGI(target: GLenum, pname: GLenum, params: *mut GLint) {
    glGetColorTableParameteriv(target, pname, params)
}
