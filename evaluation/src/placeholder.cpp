// Placeholder translation unit of the evaluation module until its metrics land (issue: foundation).
namespace remesh::eval {
void evaluation_placeholder() {}
} // namespace remesh::eval
