#include "glref/gl_api.h"

#include <stdexcept>
#include <string>

namespace rastray::glref {

namespace {
template <class F>
void load(GlProcLookup lookup, F& f, const char* name) {
  f = reinterpret_cast<F>(lookup(name));
  if (!f) throw std::runtime_error(std::string("gl: this OpenGL has no ") + name);
}
}  // namespace

GlApi load_gl_api(GlProcLookup lookup) {
  GlApi g{};
  load(lookup, g.GetString, "glGetString");
  load(lookup, g.GetStringi, "glGetStringi");
  load(lookup, g.GetIntegerv, "glGetIntegerv");
  load(lookup, g.GetError, "glGetError");
  load(lookup, g.Viewport, "glViewport");
  load(lookup, g.Enable, "glEnable");
  load(lookup, g.Disable, "glDisable");
  load(lookup, g.DepthFunc, "glDepthFunc");
  load(lookup, g.ClipControl, "glClipControl");
  load(lookup, g.Finish, "glFinish");
  load(lookup, g.GenQueries, "glGenQueries");
  load(lookup, g.DeleteQueries, "glDeleteQueries");
  load(lookup, g.BeginQuery, "glBeginQuery");
  load(lookup, g.EndQuery, "glEndQuery");
  load(lookup, g.GetQueryObjectui64v, "glGetQueryObjectui64v");
  load(lookup, g.GenFramebuffers, "glGenFramebuffers");
  load(lookup, g.DeleteFramebuffers, "glDeleteFramebuffers");
  load(lookup, g.BindFramebuffer, "glBindFramebuffer");
  load(lookup, g.FramebufferRenderbuffer, "glFramebufferRenderbuffer");
  load(lookup, g.FramebufferTexture2D, "glFramebufferTexture2D");
  load(lookup, g.FramebufferTextureLayer, "glFramebufferTextureLayer");
  load(lookup, g.CheckFramebufferStatus, "glCheckFramebufferStatus");
  load(lookup, g.GetFramebufferAttachmentParameteriv, "glGetFramebufferAttachmentParameteriv");
  load(lookup, g.GenRenderbuffers, "glGenRenderbuffers");
  load(lookup, g.DeleteRenderbuffers, "glDeleteRenderbuffers");
  load(lookup, g.BindRenderbuffer, "glBindRenderbuffer");
  load(lookup, g.RenderbufferStorage, "glRenderbufferStorage");
  load(lookup, g.DrawBuffers, "glDrawBuffers");
  load(lookup, g.ReadBuffer, "glReadBuffer");
  load(lookup, g.ReadPixels, "glReadPixels");
  load(lookup, g.PixelStorei, "glPixelStorei");
  load(lookup, g.ClearBufferfv, "glClearBufferfv");
  load(lookup, g.ClearBufferuiv, "glClearBufferuiv");
  load(lookup, g.GenTextures, "glGenTextures");
  load(lookup, g.DeleteTextures, "glDeleteTextures");
  load(lookup, g.BindTexture, "glBindTexture");
  load(lookup, g.ActiveTexture, "glActiveTexture");
  load(lookup, g.TexImage2D, "glTexImage2D");
  load(lookup, g.TexImage3D, "glTexImage3D");
  load(lookup, g.TexParameteri, "glTexParameteri");
  load(lookup, g.GenBuffers, "glGenBuffers");
  load(lookup, g.DeleteBuffers, "glDeleteBuffers");
  load(lookup, g.BindBuffer, "glBindBuffer");
  load(lookup, g.BufferData, "glBufferData");
  load(lookup, g.GenVertexArrays, "glGenVertexArrays");
  load(lookup, g.DeleteVertexArrays, "glDeleteVertexArrays");
  load(lookup, g.BindVertexArray, "glBindVertexArray");
  load(lookup, g.EnableVertexAttribArray, "glEnableVertexAttribArray");
  load(lookup, g.VertexAttribPointer, "glVertexAttribPointer");
  load(lookup, g.VertexAttribIPointer, "glVertexAttribIPointer");
  load(lookup, g.DrawArrays, "glDrawArrays");
  load(lookup, g.CreateShader, "glCreateShader");
  load(lookup, g.ShaderSource, "glShaderSource");
  load(lookup, g.CompileShader, "glCompileShader");
  load(lookup, g.GetShaderiv, "glGetShaderiv");
  load(lookup, g.GetShaderInfoLog, "glGetShaderInfoLog");
  load(lookup, g.DeleteShader, "glDeleteShader");
  load(lookup, g.CreateProgram, "glCreateProgram");
  load(lookup, g.AttachShader, "glAttachShader");
  load(lookup, g.LinkProgram, "glLinkProgram");
  load(lookup, g.GetProgramiv, "glGetProgramiv");
  load(lookup, g.GetProgramInfoLog, "glGetProgramInfoLog");
  load(lookup, g.DeleteProgram, "glDeleteProgram");
  load(lookup, g.UseProgram, "glUseProgram");
  load(lookup, g.GetUniformLocation, "glGetUniformLocation");
  load(lookup, g.Uniform1i, "glUniform1i");
  load(lookup, g.Uniform1ui, "glUniform1ui");
  load(lookup, g.Uniform1f, "glUniform1f");
  load(lookup, g.Uniform1iv, "glUniform1iv");
  load(lookup, g.Uniform3fv, "glUniform3fv");
  load(lookup, g.UniformMatrix4fv, "glUniformMatrix4fv");
  return g;
}

}  // namespace rastray::glref
