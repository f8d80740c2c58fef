#include "gl_util.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace drive {

namespace {

GLuint compile(const std::string& name, GLenum type, const char* src) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint n = 0;
        glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
        std::vector<char> log(static_cast<std::size_t>(n) + 1);
        glGetShaderInfoLog(s, n, nullptr, log.data());
        glDeleteShader(s);
        throw std::runtime_error("shader '" + name + "' (" + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                                 ") does not compile: " + log.data());
    }
    return s;
}

} // namespace

GLuint compile_program(const std::string& name, const char* vs, const char* fs) {
    const GLuint v = compile(name, GL_VERTEX_SHADER, vs), f = compile(name, GL_FRAGMENT_SHADER, fs);
    const GLuint p = glCreateProgram();
    glAttachShader(p, v);
    glAttachShader(p, f);
    glLinkProgram(p);
    glDeleteShader(v);
    glDeleteShader(f);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint n = 0;
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
        std::vector<char> log(static_cast<std::size_t>(n) + 1);
        glGetProgramInfoLog(p, n, nullptr, log.data());
        glDeleteProgram(p);
        throw std::runtime_error("shader program '" + name + "' does not link: " + log.data());
    }
    return p;
}

void set_uniform(GLuint p, const char* name, const M4& m) {
    glUniformMatrix4fv(glGetUniformLocation(p, name), 1, GL_FALSE, m.data());
}
void set_uniform(GLuint p, const char* name, V3 v) { glUniform3f(glGetUniformLocation(p, name), v.x, v.y, v.z); }
void set_uniform(GLuint p, const char* name, float v) { glUniform1f(glGetUniformLocation(p, name), v); }
void set_uniform(GLuint p, const char* name, int v) { glUniform1i(glGetUniformLocation(p, name), v); }

GpuMesh::GpuMesh(const MeshData& d) : count_(static_cast<GLsizei>(d.indices.size())) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.vertices.size() * sizeof(MeshVertex)), d.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(d.indices.size() * sizeof(std::uint32_t)),
                 d.indices.data(), GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(MeshVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(MeshVertex, colour)));
    glBindVertexArray(0);
}

void GpuMesh::update_vertices(const MeshData& d) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(d.vertices.size() * sizeof(MeshVertex)),
                    d.vertices.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

GpuMesh::~GpuMesh() {
    if (ebo_) glDeleteBuffers(1, &ebo_);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
}

GpuMesh::GpuMesh(GpuMesh&& o) noexcept
    : vao_(std::exchange(o.vao_, 0)), vbo_(std::exchange(o.vbo_, 0)), ebo_(std::exchange(o.ebo_, 0)),
      count_(std::exchange(o.count_, 0)) {}

GpuMesh& GpuMesh::operator=(GpuMesh&& o) noexcept {
    std::swap(vao_, o.vao_);
    std::swap(vbo_, o.vbo_);
    std::swap(ebo_, o.ebo_);
    std::swap(count_, o.count_);
    return *this;
}

void GpuMesh::draw() const {
    if (!count_) return;
    glBindVertexArray(vao_);
    glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
}

StreamVertices::StreamVertices(std::initializer_list<int> components) {
    for (int c : components) stride_ += c;
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    GLuint index = 0;
    int offset = 0;
    for (int c : components) {
        glEnableVertexAttribArray(index);
        glVertexAttribPointer(index, c, GL_FLOAT, GL_FALSE, stride_ * static_cast<GLsizei>(sizeof(float)),
                              reinterpret_cast<void*>(offset * sizeof(float)));
        ++index;
        offset += c;
    }
    glBindVertexArray(0);
}

StreamVertices::~StreamVertices() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

GLsizei StreamVertices::upload(const std::vector<float>& data) const {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STREAM_DRAW);
    return static_cast<GLsizei>(data.size() / static_cast<std::size_t>(stride_));
}

} // namespace drive
