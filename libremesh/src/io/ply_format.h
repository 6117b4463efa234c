// The PLY header model (elements, scalar and list properties) shared by the PLY reader and writer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace remesh::io::detail {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

/// The type of a PLY type name (both the "char"... and the "int8"... spellings), or nothing.
inline std::optional<PlyType> ply_type(std::string_view name)
{
    struct Entry {
        std::string_view a, b;
        PlyType type;
    };
    static constexpr Entry kTypes[] = {
        {"char", "int8", PlyType::Int8},      {"uchar", "uint8", PlyType::UInt8},
        {"short", "int16", PlyType::Int16},   {"ushort", "uint16", PlyType::UInt16},
        {"int", "int32", PlyType::Int32},     {"uint", "uint32", PlyType::UInt32},
        {"float", "float32", PlyType::Float32}, {"double", "float64", PlyType::Float64},
    };
    for (const Entry& e : kTypes)
        if (name == e.a || name == e.b)
            return e.type;
    return std::nullopt;
}

inline int ply_size(PlyType t)
{
    switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
    }
    return 1;
}

inline bool ply_is_integer(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32; ///< the item type of a list
    bool is_list = false;
    PlyType count_type = PlyType::UInt8;
};

struct PlyElement {
    std::string name;
    std::int64_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

} // namespace remesh::io::detail
