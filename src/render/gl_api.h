/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * Private to src/render: the OpenGL functions the renderer calls, reached through one table
 * that the context backend fills when it loads its library (gl_context_osmesa.c opens
 * libOSMesa with dlopen on the first renderer, so a process that draws nothing - `data`,
 * `list`, a sweep - never loads libOSMesa and libLLVM).
 *
 * Include this instead of <GL/gl.h>: it gives GL's types and enums, and turns every glXxx
 * call in the renderer into a call through the table (`glClear(m)` is
 * `fr_gl()->Clear(m)`). A GL function that is not listed here does not link (GL 1.x) or
 * does not compile (later ones): add it to FR_GL_FUNCTIONS and to the #defines below.
 */
#ifndef FLATRIDE_GL_API_H
#define FLATRIDE_GL_API_H

#include <GL/gl.h>
#include <GL/glext.h>

#include "flatride/status.h"

/* X(return type, name without the gl prefix, (parameters)) */
#define FR_GL_FUNCTIONS(X) \
    X(void, ActiveTexture, (GLenum texture)) \
    X(void, AttachShader, (GLuint program, GLuint shader)) \
    X(void, BindBuffer, (GLenum target, GLuint buffer)) \
    X(void, BindFragDataLocation, (GLuint program, GLuint color, const GLchar *name)) \
    X(void, BindFramebuffer, (GLenum target, GLuint framebuffer)) \
    X(void, BindRenderbuffer, (GLenum target, GLuint renderbuffer)) \
    X(void, BindTexture, (GLenum target, GLuint texture)) \
    X(void, BindVertexArray, (GLuint array)) \
    X(void, BlendEquation, (GLenum mode)) \
    X(void, BlendEquationSeparate, (GLenum modeRGB, GLenum modeAlpha)) \
    X(void, BlendFunc, (GLenum sfactor, GLenum dfactor)) \
    X(void, BlendFuncSeparate, (GLenum sfactorRGB, GLenum dfactorRGB, GLenum sfactorAlpha, GLenum dfactorAlpha)) \
    X(void, BufferData, (GLenum target, GLsizeiptr size, const void *data, GLenum usage)) \
    X(void, BufferSubData, (GLenum target, GLintptr offset, GLsizeiptr size, const void *data)) \
    X(GLenum, CheckFramebufferStatus, (GLenum target)) \
    X(void, Clear, (GLbitfield mask)) \
    X(void, ClearColor, (GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha)) \
    X(void, ClearStencil, (GLint s)) \
    X(void, ColorMask, (GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha)) \
    X(void, CompileShader, (GLuint shader)) \
    X(GLuint, CreateProgram, (void)) \
    X(GLuint, CreateShader, (GLenum type)) \
    X(void, DeleteBuffers, (GLsizei n, const GLuint *buffers)) \
    X(void, DeleteFramebuffers, (GLsizei n, const GLuint *framebuffers)) \
    X(void, DeleteProgram, (GLuint program)) \
    X(void, DeleteRenderbuffers, (GLsizei n, const GLuint *renderbuffers)) \
    X(void, DeleteShader, (GLuint shader)) \
    X(void, DeleteTextures, (GLsizei n, const GLuint *textures)) \
    X(void, DeleteVertexArrays, (GLsizei n, const GLuint *arrays)) \
    X(void, Disable, (GLenum cap)) \
    X(void, DrawArrays, (GLenum mode, GLint first, GLsizei count)) \
    X(void, Enable, (GLenum cap)) \
    X(void, EnableVertexAttribArray, (GLuint index)) \
    X(void, Finish, (void)) \
    X(void, FramebufferRenderbuffer, (GLenum target, GLenum attachment, GLenum renderbuffertarget, GLuint renderbuffer)) \
    X(void, GenBuffers, (GLsizei n, GLuint *buffers)) \
    X(void, GenFramebuffers, (GLsizei n, GLuint *framebuffers)) \
    X(void, GenRenderbuffers, (GLsizei n, GLuint *renderbuffers)) \
    X(void, GenTextures, (GLsizei n, GLuint *textures)) \
    X(void, GenVertexArrays, (GLsizei n, GLuint *arrays)) \
    X(GLenum, GetError, (void)) \
    X(void, GetIntegerv, (GLenum pname, GLint *data)) \
    X(void, GetProgramBinary, (GLuint program, GLsizei bufSize, GLsizei *length, GLenum *binaryFormat, void *binary)) \
    X(void, GetProgramInfoLog, (GLuint program, GLsizei bufSize, GLsizei *length, GLchar *infoLog)) \
    X(void, GetProgramiv, (GLuint program, GLenum pname, GLint *params)) \
    X(void, GetShaderInfoLog, (GLuint shader, GLsizei bufSize, GLsizei *length, GLchar *infoLog)) \
    X(void, GetShaderiv, (GLuint shader, GLenum pname, GLint *params)) \
    X(const GLubyte *, GetString, (GLenum name)) \
    X(GLint, GetUniformLocation, (GLuint program, const GLchar *name)) \
    X(void, LinkProgram, (GLuint program)) \
    X(void, PixelStorei, (GLenum pname, GLint param)) \
    X(void, ProgramBinary, (GLuint program, GLenum binaryFormat, const void *binary, GLsizei length)) \
    X(void, ProgramParameteri, (GLuint program, GLenum pname, GLint value)) \
    X(void, ReadBuffer, (GLenum src)) \
    X(void, ReadPixels, (GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, void *pixels)) \
    X(void, RenderbufferStorage, (GLenum target, GLenum internalformat, GLsizei width, GLsizei height)) \
    X(void, Scissor, (GLint x, GLint y, GLsizei width, GLsizei height)) \
    X(void, ShaderSource, (GLuint shader, GLsizei count, const GLchar *const *string, const GLint *length)) \
    X(void, StencilFunc, (GLenum func, GLint ref, GLuint mask)) \
    X(void, StencilMask, (GLuint mask)) \
    X(void, StencilOp, (GLenum fail, GLenum zfail, GLenum zpass)) \
    X(void, TexImage2D, (GLenum target, GLint level, GLint internalformat, GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type, const void *pixels)) \
    X(void, TexParameteri, (GLenum target, GLenum pname, GLint param)) \
    X(void, TexSubImage2D, (GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width, GLsizei height, GLenum format, GLenum type, const void *pixels)) \
    X(void, Uniform1f, (GLint location, GLfloat v0)) \
    X(void, Uniform1i, (GLint location, GLint v0)) \
    X(void, Uniform2f, (GLint location, GLfloat v0, GLfloat v1)) \
    X(void, Uniform4f, (GLint location, GLfloat v0, GLfloat v1, GLfloat v2, GLfloat v3)) \
    X(void, UseProgram, (GLuint program)) \
    X(void, VertexAttribPointer, (GLuint index, GLint size, GLenum type, GLboolean normalized, GLsizei stride, const void *pointer)) \
    X(void, Viewport, (GLint x, GLint y, GLsizei width, GLsizei height))

typedef struct fr_gl_api {
#define FR_GL_MEMBER(ret, name, params) ret (APIENTRY *name) params;
    FR_GL_FUNCTIONS(FR_GL_MEMBER)
#undef FR_GL_MEMBER
} fr_gl_api;

/* Looks up one GL function by its full name ("glClear"); NULL when the library lacks it. */
typedef void *(*fr_gl_lookup_fn)(const char *name, void *user);

/* Fills the process's table once from lookup (the backend calls it after loading its
 * library, before it creates a context); later calls return the first result. Fails, naming
 * the first missing function, when any listed function is absent. Thread-safe. */
fr_status fr_gl_api_load(fr_gl_lookup_fn lookup, void *user, fr_error *err);

/* The table: valid after a successful fr_gl_api_load (every renderer has one). */
const fr_gl_api *fr_gl(void);

#define glActiveTexture (fr_gl()->ActiveTexture)
#define glAttachShader (fr_gl()->AttachShader)
#define glBindBuffer (fr_gl()->BindBuffer)
#define glBindFragDataLocation (fr_gl()->BindFragDataLocation)
#define glBindFramebuffer (fr_gl()->BindFramebuffer)
#define glBindRenderbuffer (fr_gl()->BindRenderbuffer)
#define glBindTexture (fr_gl()->BindTexture)
#define glBindVertexArray (fr_gl()->BindVertexArray)
#define glBlendEquation (fr_gl()->BlendEquation)
#define glBlendEquationSeparate (fr_gl()->BlendEquationSeparate)
#define glBlendFunc (fr_gl()->BlendFunc)
#define glBlendFuncSeparate (fr_gl()->BlendFuncSeparate)
#define glBufferData (fr_gl()->BufferData)
#define glBufferSubData (fr_gl()->BufferSubData)
#define glCheckFramebufferStatus (fr_gl()->CheckFramebufferStatus)
#define glClear (fr_gl()->Clear)
#define glClearColor (fr_gl()->ClearColor)
#define glClearStencil (fr_gl()->ClearStencil)
#define glColorMask (fr_gl()->ColorMask)
#define glCompileShader (fr_gl()->CompileShader)
#define glCreateProgram (fr_gl()->CreateProgram)
#define glCreateShader (fr_gl()->CreateShader)
#define glDeleteBuffers (fr_gl()->DeleteBuffers)
#define glDeleteFramebuffers (fr_gl()->DeleteFramebuffers)
#define glDeleteProgram (fr_gl()->DeleteProgram)
#define glDeleteRenderbuffers (fr_gl()->DeleteRenderbuffers)
#define glDeleteShader (fr_gl()->DeleteShader)
#define glDeleteTextures (fr_gl()->DeleteTextures)
#define glDeleteVertexArrays (fr_gl()->DeleteVertexArrays)
#define glDisable (fr_gl()->Disable)
#define glDrawArrays (fr_gl()->DrawArrays)
#define glEnable (fr_gl()->Enable)
#define glEnableVertexAttribArray (fr_gl()->EnableVertexAttribArray)
#define glFinish (fr_gl()->Finish)
#define glFramebufferRenderbuffer (fr_gl()->FramebufferRenderbuffer)
#define glGenBuffers (fr_gl()->GenBuffers)
#define glGenFramebuffers (fr_gl()->GenFramebuffers)
#define glGenRenderbuffers (fr_gl()->GenRenderbuffers)
#define glGenTextures (fr_gl()->GenTextures)
#define glGenVertexArrays (fr_gl()->GenVertexArrays)
#define glGetError (fr_gl()->GetError)
#define glGetIntegerv (fr_gl()->GetIntegerv)
#define glGetProgramBinary (fr_gl()->GetProgramBinary)
#define glGetProgramInfoLog (fr_gl()->GetProgramInfoLog)
#define glGetProgramiv (fr_gl()->GetProgramiv)
#define glGetShaderInfoLog (fr_gl()->GetShaderInfoLog)
#define glGetShaderiv (fr_gl()->GetShaderiv)
#define glGetString (fr_gl()->GetString)
#define glGetUniformLocation (fr_gl()->GetUniformLocation)
#define glLinkProgram (fr_gl()->LinkProgram)
#define glPixelStorei (fr_gl()->PixelStorei)
#define glProgramBinary (fr_gl()->ProgramBinary)
#define glProgramParameteri (fr_gl()->ProgramParameteri)
#define glReadBuffer (fr_gl()->ReadBuffer)
#define glReadPixels (fr_gl()->ReadPixels)
#define glRenderbufferStorage (fr_gl()->RenderbufferStorage)
#define glScissor (fr_gl()->Scissor)
#define glShaderSource (fr_gl()->ShaderSource)
#define glStencilFunc (fr_gl()->StencilFunc)
#define glStencilMask (fr_gl()->StencilMask)
#define glStencilOp (fr_gl()->StencilOp)
#define glTexImage2D (fr_gl()->TexImage2D)
#define glTexParameteri (fr_gl()->TexParameteri)
#define glTexSubImage2D (fr_gl()->TexSubImage2D)
#define glUniform1f (fr_gl()->Uniform1f)
#define glUniform1i (fr_gl()->Uniform1i)
#define glUniform2f (fr_gl()->Uniform2f)
#define glUniform4f (fr_gl()->Uniform4f)
#define glUseProgram (fr_gl()->UseProgram)
#define glVertexAttribPointer (fr_gl()->VertexAttribPointer)
#define glViewport (fr_gl()->Viewport)

#endif
