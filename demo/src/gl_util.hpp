// Small OpenGL helpers: shader programs and meshes on the GPU. Needs a current GL 3.3 core
// context (libepoxy resolves the entry points).
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include <epoxy/gl.h>

#include "gl_math.hpp"
#include "mesh_data.hpp"

namespace drive {

// Compiles and links a program; throws std::runtime_error with the compiler's log, naming it.
GLuint compile_program(const std::string& name, const char* vertex_src, const char* fragment_src);

void set_uniform(GLuint program, const char* name, const M4& m);
void set_uniform(GLuint program, const char* name, V3 v);
void set_uniform(GLuint program, const char* name, float v);
void set_uniform(GLuint program, const char* name, int v);

// A program that deletes itself.
class Program {
public:
    Program() = default;
    Program(const std::string& name, const char* vs, const char* fs) : id_(compile_program(name, vs, fs)) {}
    ~Program() { if (id_) glDeleteProgram(id_); }
    Program(Program&& o) noexcept : id_(o.id_) { o.id_ = 0; }
    Program& operator=(Program&& o) noexcept { std::swap(id_, o.id_); return *this; }
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    GLuint id() const { return id_; }
    void use() const { glUseProgram(id_); }

private:
    GLuint id_ = 0;
};

// An indexed triangle mesh in a vertex array: attribute 0 position, 1 normal, 2 colour.
class GpuMesh {
public:
    GpuMesh() = default;
    explicit GpuMesh(const MeshData& data);
    ~GpuMesh();
    GpuMesh(GpuMesh&& o) noexcept;
    GpuMesh& operator=(GpuMesh&& o) noexcept;
    GpuMesh(const GpuMesh&) = delete;
    GpuMesh& operator=(const GpuMesh&) = delete;

    void draw() const;
    bool empty() const { return count_ == 0; }
    // New vertex data for the same triangles (a dented body): as many vertices as before.
    void update_vertices(const MeshData& data);

private:
    GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
    GLsizei count_ = 0;
};

// Vertices rebuilt every frame (debug lines, the shadow patch): interleaved floats whose
// attributes 0, 1, ... have the given component counts.
class StreamVertices {
public:
    explicit StreamVertices(std::initializer_list<int> components);
    ~StreamVertices();
    StreamVertices(const StreamVertices&) = delete;
    StreamVertices& operator=(const StreamVertices&) = delete;

    // Uploads the floats and leaves the vertex array bound; returns the vertex count.
    GLsizei upload(const std::vector<float>& data) const;

private:
    GLuint vao_ = 0, vbo_ = 0;
    int stride_ = 0; // floats per vertex
};

} // namespace drive
