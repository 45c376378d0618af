#include "gl/shader.hpp"

#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <vector>

namespace singletrack::render {

namespace {
GLuint compile(GLenum kind, const std::string& source, const std::string& name) {
  const GLuint s = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::vector<char> log(std::size_t(std::max(len, 1)));
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    throw std::runtime_error("shader '" + name + "' does not compile: " + log.data());
  }
  return s;
}
}  // namespace

Shader::Shader(const std::string& vs, const std::string& fs, const std::string& name) {
  const GLuint v = compile(GL_VERTEX_SHADER, vs, name), f = compile(GL_FRAGMENT_SHADER, fs, name);
  program_ = glCreateProgram();
  glAttachShader(program_, v);
  glAttachShader(program_, f);
  glLinkProgram(program_);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    throw std::runtime_error("shader '" + name + "' does not link: " + log);
  }
}

Shader::~Shader() {
  glDeleteProgram(program_);
}

GLint Shader::location(const char* name) {
  auto it = locations_.find(name);
  if (it == locations_.end())
    it = locations_.emplace(name, glGetUniformLocation(program_, name)).first;
  return it->second;
}
void Shader::set(const char* n, const glm::mat4& m) {
  glUniformMatrix4fv(location(n), 1, GL_FALSE, glm::value_ptr(m));
}
void Shader::set(const char* n, const glm::vec3& v) {
  glUniform3fv(location(n), 1, glm::value_ptr(v));
}
void Shader::set(const char* n, const glm::vec4& v) {
  glUniform4fv(location(n), 1, glm::value_ptr(v));
}
void Shader::set(const char* n, float v) {
  glUniform1f(location(n), v);
}
void Shader::set_array(const char* n, const std::vector<glm::mat4>& m) {
  if (!m.empty())
    glUniformMatrix4fv(location(n), GLsizei(m.size()), GL_FALSE, glm::value_ptr(m[0]));
}
void Shader::set(const char* n, int v) {
  glUniform1i(location(n), v);
}

}  // namespace singletrack::render
