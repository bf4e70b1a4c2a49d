#pragma once
// The OpenGL entry points the painter calls, as a table of function
// pointers that a GlContext fills in (render/gl_context.h) when it is made.
//
// Why not call the GL functions directly: libOSMesa exports them, but a
// program linked against it maps Mesa and the whole of LLVM (llvmpipe) at
// start-up, 52 MB of resident memory and ~15 ms, in every process, whether
// it renders or not (measured: an empty C program is 1 MB resident, 53 MB
// once linked with -lOSMesa). Most `tooluse` processes never render (runs,
// sweeps' trials, `execute`), so the library is loaded only when the first
// context is made. The table lists exactly the functions the painter uses;
// a function missing from the library is an error when the context is made,
// not a crash at the first draw.
//
// The GL headers are included for their types and enums only; the types of
// the pointers are taken from their prototypes (decltype is unevaluated, so
// nothing here refers to a GL symbol at link time).
#if defined(__gl_h_) && !defined(GL_GLEXT_PROTOTYPES)
#error "include render/gl_api.h before any GL header: it needs the GL 3 prototypes"
#endif
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

namespace tooluse::render {

// X(name): the GL function gl##name.
#define TOOLUSE_GL_FUNCTIONS(X)                                                          \
  X(BindFramebuffer) X(BindRenderbuffer) X(BindTexture) X(BlendFuncSeparate)             \
  X(CheckFramebufferStatus) X(Clear) X(ClearColor) X(ClearDepth) X(ClearStencil)         \
  X(ColorPointer) X(DeleteFramebuffers) X(DeleteRenderbuffers) X(DeleteTextures)         \
  X(Disable) X(DisableClientState) X(DrawArrays) X(Enable) X(EnableClientState)          \
  X(Finish) X(FramebufferRenderbuffer) X(GenFramebuffers) X(GenRenderbuffers)            \
  X(GenTextures) X(GetError) X(GetString) X(LoadIdentity) X(MatrixMode) X(Ortho)         \
  X(PixelStorei) X(ReadPixels) X(RenderbufferStorage) X(StencilFunc) X(StencilMask)      \
  X(StencilOp) X(TexCoordPointer) X(TexEnvi) X(TexImage2D) X(TexParameteri)              \
  X(TexSubImage2D) X(VertexPointer) X(Viewport)

struct GlApi {
#define TOOLUSE_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  TOOLUSE_GL_FUNCTIONS(TOOLUSE_GL_MEMBER)
#undef TOOLUSE_GL_MEMBER
};

}  // namespace tooluse::render
