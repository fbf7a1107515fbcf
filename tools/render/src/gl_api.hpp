// The OpenGL entry points the renderer uses, loaded through the backend's GetProcAddress
// (eglGetProcAddress or OSMesaGetProcAddress). Nothing links libGL: EGL and OSMesa each bring
// their own dispatch, and calling through this table keeps the two from mixing.
#pragma once

#include <GL/gl.h>
#include <GL/glext.h>

#include <functional>
#include <string>
#include <type_traits>

namespace spanbench::render {

// X(member, gl name, signature) for every function the renderer calls.
#define SPANBENCH_GL_FUNCTIONS(X)                                                                \
    X(GetError, glGetError, GLenum (*)())                                                        \
    X(GetString, glGetString, const GLubyte* (*)(GLenum))                                        \
    X(GetIntegerv, glGetIntegerv, void (*)(GLenum, GLint*))                                      \
    X(Viewport, glViewport, void (*)(GLint, GLint, GLsizei, GLsizei))                            \
    X(ClearColor, glClearColor, void (*)(GLfloat, GLfloat, GLfloat, GLfloat))                    \
    X(Clear, glClear, void (*)(GLbitfield))                                                      \
    X(Enable, glEnable, void (*)(GLenum))                                                        \
    X(Disable, glDisable, void (*)(GLenum))                                                      \
    X(DepthFunc, glDepthFunc, void (*)(GLenum))                                                  \
    X(DepthMask, glDepthMask, void (*)(GLboolean))                                               \
    X(BlendFunc, glBlendFunc, void (*)(GLenum, GLenum))                                          \
    X(PolygonOffset, glPolygonOffset, void (*)(GLfloat, GLfloat))                                \
    X(MatrixMode, glMatrixMode, void (*)(GLenum))                                                \
    X(LoadMatrixd, glLoadMatrixd, void (*)(const GLdouble*))                                     \
    X(EnableClientState, glEnableClientState, void (*)(GLenum))                                  \
    X(DisableClientState, glDisableClientState, void (*)(GLenum))                                \
    X(VertexPointer, glVertexPointer, void (*)(GLint, GLenum, GLsizei, const void*))             \
    X(ColorPointer, glColorPointer, void (*)(GLint, GLenum, GLsizei, const void*))               \
    X(DrawArrays, glDrawArrays, void (*)(GLenum, GLint, GLsizei))                                \
    X(LineWidth, glLineWidth, void (*)(GLfloat))                                                 \
    X(PointSize, glPointSize, void (*)(GLfloat))                                                 \
    X(Fogi, glFogi, void (*)(GLenum, GLint))                                                     \
    X(Fogf, glFogf, void (*)(GLenum, GLfloat))                                                   \
    X(Fogfv, glFogfv, void (*)(GLenum, const GLfloat*))                                          \
    X(PixelStorei, glPixelStorei, void (*)(GLenum, GLint))                                       \
    X(ReadBuffer, glReadBuffer, void (*)(GLenum))                                                \
    X(ReadPixels, glReadPixels, void (*)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*)) \
    X(Finish, glFinish, void (*)())                                                              \
    X(GenFramebuffers, glGenFramebuffers, void (*)(GLsizei, GLuint*))                            \
    X(DeleteFramebuffers, glDeleteFramebuffers, void (*)(GLsizei, const GLuint*))                \
    X(BindFramebuffer, glBindFramebuffer, void (*)(GLenum, GLuint))                              \
    X(CheckFramebufferStatus, glCheckFramebufferStatus, GLenum (*)(GLenum))                      \
    X(GenRenderbuffers, glGenRenderbuffers, void (*)(GLsizei, GLuint*))                          \
    X(DeleteRenderbuffers, glDeleteRenderbuffers, void (*)(GLsizei, const GLuint*))              \
    X(BindRenderbuffer, glBindRenderbuffer, void (*)(GLenum, GLuint))                            \
    X(RenderbufferStorage, glRenderbufferStorage, void (*)(GLenum, GLenum, GLsizei, GLsizei))    \
    X(FramebufferRenderbuffer, glFramebufferRenderbuffer, void (*)(GLenum, GLenum, GLenum, GLuint))

struct GlApi {
#define SPANBENCH_GL_MEMBER(member, name, type) std::remove_cv_t<type> member = nullptr;
    SPANBENCH_GL_FUNCTIONS(SPANBENCH_GL_MEMBER)
#undef SPANBENCH_GL_MEMBER
};

/// Fills every entry through `lookup`; returns the name of the first one missing, or "".
std::string LoadGlApi(const std::function<void*(const char*)>& lookup, GlApi& api);

}  // namespace spanbench::render
