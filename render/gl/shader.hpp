// A linked GLSL program with uniform lookups by name.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/gl.hpp"

namespace singletrack::render {

class Shader {
 public:
  // Compiles and links; throws std::runtime_error with the driver's log on failure.
  Shader(const std::string& vertex_source, const std::string& fragment_source,
         const std::string& name);
  ~Shader();
  Shader(const Shader&) = delete;
  Shader& operator=(const Shader&) = delete;

  void use() const { glUseProgram(program_); }
  void set(const char* name, const glm::mat4& m);
  void set(const char* name, const glm::vec3& v);
  void set(const char* name, const glm::vec4& v);
  void set(const char* name, float v);
  void set(const char* name, int v);
  void set_array(const char* name, const std::vector<glm::mat4>& m);

 private:
  GLint location(const char* name);
  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace singletrack::render
