#pragma once
// Described structs (fields.hpp) in binary: the fields in the same order as
// in JSON, each in a fixed encoding (docs/file-format.md, "Binary files").
// Everything is stored exactly as in memory, so binary round trips are bit
// for bit, including the unused numbers of a FloatValue.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "mote/io/limits.hpp"

#include "byte_io.hpp"
#include "enum_names.hpp"
#include "fields.hpp"

namespace mote::io::detail {

/// Whether `text` is well-formed UTF-8 (JSON files can only hold such strings).
bool is_utf8(std::string_view text);

class BinaryWriter {
public:
    /// `version`: the fields of which version to write; every field by default
    /// (files are always written in the current version: only sizes of older
    /// ones are measured with less).
    explicit BinaryWriter(ByteWriter& out, std::uint32_t version = ~0u) : out_(out), version_(version) {}

    template <typename T>
    void field(std::string_view, const T& value) {
        put(value);
    }
    void angle(std::string_view, float radians) { put(radians); }
    void angle(std::string_view, const FloatValue& radians) { put(radians); }
    bool since(std::uint32_t version) const { return version_ >= version; }
    /// A mesh spawn shape's triangles (spawn_mesh_io.cpp): binary files are self-contained.
    void spawn_mesh(const std::shared_ptr<const SpawnMesh>& mesh);

    void put(bool v) { out_.u8(v ? 1 : 0); }
    void put(float v) { out_.f32(v); }
    void put(std::uint32_t v) { out_.u32(v); }
    void put(std::uint64_t v) { out_.u64(v); }
    void put(const std::optional<std::uint32_t>& v) {
        put(v.has_value());
        if (v) put(*v);
    }
    void put(const std::string& v) {
        out_.u32(static_cast<std::uint32_t>(v.size()));
        out_.raw(v);
    }
    void put(vec3 v) { put(v.x), put(v.y), put(v.z); }
    void put(vec4 v) { put(v.x), put(v.y), put(v.z), put(v.w); }
    void put(quat q) { put(q.w), put(q.x), put(q.y), put(q.z); }
    void put(const FloatValue& v) {
        put(v.mode);
        put(v.value), put(v.min), put(v.max);
    }
    void put(const std::vector<float>& values) {
        out_.u32(static_cast<std::uint32_t>(values.size()));
        for (float v : values) put(v);
    }
    template <NamedEnum E>
    void put(E value) {
        out_.u8(static_cast<std::uint8_t>(value));
    }
    template <typename T>
    requires Described<T>
    void put(const T& value) { describe(*this, value); }

    template <typename T>
    requires Described<T>
    void put(const std::vector<T>& values) {
        out_.u32(static_cast<std::uint32_t>(values.size()));
        for (const T& v : values) put(v);
    }

    ByteWriter& bytes() { return out_; }

private:
    ByteWriter& out_;
    std::uint32_t version_;
};

class BinaryReader {
public:
    /// `version`: the payload's, from its header.
    BinaryReader(ByteReader& in, std::uint32_t version) : in_(in), version_(version) {}

    bool since(std::uint32_t version) const { return version_ >= version; }
    std::uint32_t version() const { return version_; }

    template <typename T>
    void field(std::string_view name, T& value) {
        in_.push("." + std::string(name));
        get(value);
        in_.pop();
    }
    void angle(std::string_view name, float& radians) { field(name, radians); }
    void angle(std::string_view name, FloatValue& radians) { field(name, radians); }
    /// A mesh spawn shape's triangles (spawn_mesh_io.cpp).
    void spawn_mesh(std::shared_ptr<const SpawnMesh>& mesh);

    bool get(bool& v) {
        std::uint8_t byte = 0;
        if (!in_.u8(byte)) return false;
        if (byte > 1) {
            in_.fail("must be 0 or 1", std::to_string(byte));
            return false;
        }
        v = byte == 1;
        return true;
    }
    bool get(float& v) { return in_.f32(v); }
    bool get(std::uint32_t& v) { return in_.u32(v); }
    bool get(std::uint64_t& v) { return in_.u64(v); }
    bool get(std::optional<std::uint32_t>& v) {
        bool present = false;
        if (!get(present)) return false;
        if (!present) {
            v.reset();
            return true;
        }
        std::uint32_t value = 0;
        if (!get(value)) return false;
        v = value;
        return true;
    }
    bool get(std::string& v) {
        std::uint32_t size = 0;
        if (!in_.u32(size)) return false;
        if (size > kMaxStringBytes) {
            in_.fail("must be at most " + std::to_string(kMaxStringBytes) + " bytes long",
                     std::to_string(size) + " bytes");
            return false;
        }
        if (!in_.raw(size, v)) return false;
        if (!is_utf8(v)) {
            in_.fail("must be valid UTF-8", "");
            return false;
        }
        return true;
    }
    bool get(vec3& v) { return get(v.x) && get(v.y) && get(v.z); }
    bool get(vec4& v) { return get(v.x) && get(v.y) && get(v.z) && get(v.w); }
    bool get(quat& q) { return get(q.w) && get(q.x) && get(q.y) && get(q.z); }
    bool get(FloatValue& v) {
        in_.push(".mode");
        const bool mode = get(v.mode);
        in_.pop();
        return mode && get(v.value) && get(v.min) && get(v.max);
    }
    bool get(std::vector<float>& values) {
        std::uint32_t count = 0;
        if (!in_.u32(count)) return false;
        if (count > kMaxDurations) {
            in_.fail("must hold at most " + std::to_string(kMaxDurations) + " values",
                     std::to_string(count) + " values");
            return false;
        }
        if (!in_.fits(count, 4, "values")) return false;
        values.assign(count, 0.0f);
        for (float& v : values) {
            if (!get(v)) return false;
        }
        return true;
    }
    template <NamedEnum E>
    bool get(E& value) {
        std::uint8_t index = 0;
        if (!in_.u8(index)) return false;
        if (index >= enum_count<E>()) {
            in_.fail("must be one of " + enum_choices<E>() + " (0 to " + std::to_string(enum_count<E>() - 1) + ")",
                     std::to_string(index));
            return false;
        }
        value = static_cast<E>(index);
        return true;
    }
    template <typename T>
    requires Described<T>
    bool get(T& value) {
        describe(*this, value);
        return !in_.failed();
    }

    /// A list of described structs (curve keys): a u32 count, then each.
    template <typename T>
    requires Described<T>
    bool get(std::vector<T>& values) {
        std::uint32_t count = 0;
        if (!in_.u32(count)) return false;
        if (count > kMaxCurveKeysRead) {
            in_.fail("must hold at most " + std::to_string(kMaxCurveKeysRead) + " values",
                     std::to_string(count) + " values");
            return false;
        }
        if (!in_.fits(count, 8, "keys")) return false;  // the smallest key is two floats
        values.assign(count, T{});
        for (std::uint32_t k = 0; k < count; ++k) {
            in_.push("[" + std::to_string(k) + "]");
            const bool ok = get(values[k]);
            in_.pop();
            if (!ok) return false;
        }
        return true;
    }

    ByteReader& bytes() { return in_; }

private:
    ByteReader& in_;
    std::uint32_t version_;
};

}  // namespace mote::io::detail
