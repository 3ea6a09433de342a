// World snapshots: a scene and a WorldState, binary only.
//
// Payload, after the scene's layout (scene_binary.hpp):
//   f64 time, f64 accumulator, u64 next_ordinal, u32 count, then per emitter:
//   u32 desc index, bool has_active, EmitterDesc active, u64 ordinal,
//   u64 stream_key, u8 playback state, f64 clock, f64 flow_carry,
//   u64 next_spawn, u64 total_spawned, Transform, vec3 velocity, particles.
//   Particles: u32 n; x, y, z, vx, vy, vz, birth_time (n f32 each), id (n
//   u32), then lifetime, inv_mass, radius, restitution: bool stored, n f32;
//   (version 7) rotation, angular_velocity, size: bool stored, n f32; color,
//   sub_spawned: bool stored, n u32. The emitter's state has (version 7)
//   f64 distance_carry, vec3 last_position and bool has_last_position after
//   flow_carry.
//   Then (version 4) u32 count, per world collider: Transform from, Transform to.

#include "mote/io/snapshot_file.hpp"

#include <charconv>
#include <cmath>

#include "mote/io/limits.hpp"

#include "binary_header.hpp"
#include "file_access.hpp"
#include "loading.hpp"
#include "scene_binary.hpp"

namespace mote::io {

using namespace detail;

namespace {

constexpr std::size_t kParticleBytes = std::size_t{8} * 4;          // seven f32 columns and the u32 id
constexpr std::size_t kMinEmitterStateBytes = 100;                  // far below any real one
constexpr std::size_t kColliderPoseBytes = std::size_t{2} * 7 * 4;  // two transforms of seven f32

std::string format_seconds(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

void put_column(BinaryWriter& out, const std::vector<float>& values) {
    for (float v : values) out.put(v);
}

void write_particles(BinaryWriter& out, const ParticleState& p) {
    out.put(static_cast<std::uint32_t>(p.x.size()));
    for (const auto* column : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.birth_time}) put_column(out, *column);
    for (std::uint32_t id : p.id) out.put(id);
    for (const OptionalFloats* column : {&p.lifetime, &p.inv_mass, &p.radius, &p.restitution}) {
        out.put(column->stored);
        if (column->stored) put_column(out, column->values);
    }
    for (const OptionalFloats* column : {&p.rotation, &p.angular_velocity, &p.size}) {  // version 7
        out.put(column->stored);
        if (column->stored) put_column(out, column->values);
    }
    for (const OptionalUints* column : {&p.color, &p.sub_spawned}) {
        out.put(column->stored);
        if (column->stored) {
            for (std::uint32_t v : column->values) out.put(v);
        }
    }
}

template <typename T>
bool read_column(BinaryReader& in, std::uint32_t n, std::vector<T>& out) {
    if (!in.bytes().fits(n, 4, "values")) return false;
    out.assign(n, T{});
    for (T& v : out) {
        if (!in.get(v)) return false;
    }
    return true;
}

template <typename Column>
bool read_optional(BinaryReader& in, std::uint32_t n, const char* name, Column& column) {
    ByteReader& bytes = in.bytes();
    bytes.push(name);
    if (!in.get(column.stored)) return false;
    if (column.stored && !read_column(in, n, column.values)) return false;
    bytes.pop();
    return true;
}

bool read_particles(BinaryReader& in, ParticleState& p) {
    ByteReader& bytes = in.bytes();
    std::uint32_t n = 0;
    if (!in.get(n)) return false;
    if (n > kMaxParticles) {
        bytes.fail("must hold at most " + std::to_string(kMaxParticles) + " particles", std::to_string(n));
        return false;
    }
    if (!bytes.fits(n, kParticleBytes, "particles")) return false;
    const char* names[] = {".x", ".y", ".z", ".vx", ".vy", ".vz", ".birth_time"};
    std::vector<float>* columns[] = {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.birth_time};
    for (int k = 0; k < 7; ++k) {
        bytes.push(names[k]);
        if (!read_column(in, n, *columns[k])) return false;
        bytes.pop();
    }
    bytes.push(".id");
    if (!read_column(in, n, p.id)) return false;
    bytes.pop();
    const bool version7 = in.since(7);
    return read_optional(in, n, ".lifetime", p.lifetime) && read_optional(in, n, ".inv_mass", p.inv_mass) &&
           read_optional(in, n, ".radius", p.radius) && read_optional(in, n, ".restitution", p.restitution) &&
           (!version7 ||
            (read_optional(in, n, ".rotation", p.rotation) &&
             read_optional(in, n, ".angular_velocity", p.angular_velocity) && read_optional(in, n, ".size", p.size) &&
             read_optional(in, n, ".color", p.color) && read_optional(in, n, ".sub_spawned", p.sub_spawned)));
}

void write_state(BinaryWriter& out, const EmitterState& e, const DescTable& table) {
    out.put(table.index_of(e.desc));
    out.put(e.has_active);
    out.put(e.active);
    out.put(e.ordinal);
    out.put(e.stream_key);
    out.put(e.state);
    ByteWriter& raw = out.bytes();
    raw.f64(e.clock);
    raw.f64(e.flow_carry);
    raw.f64(e.distance_carry);  // version 7
    out.put(e.last_position);
    out.put(e.has_last_position);
    out.put(e.next_spawn);
    out.put(e.total_spawned);
    out.put(e.transform);
    out.put(e.velocity);
    write_particles(out, e.particles);
}

bool read_state(BinaryReader& in, EmitterState& e, const std::vector<std::shared_ptr<EmitterDesc>>& table) {
    ByteReader& bytes = in.bytes();
    std::uint32_t index = 0;
    bytes.push(".desc");
    if (!in.get(index) || !resolve_index(in, index, table, false, e.desc)) return false;
    bytes.pop();
    in.field("has_active", e.has_active);
    in.field("active", e.active);
    in.field("ordinal", e.ordinal);
    in.field("stream_key", e.stream_key);
    in.field("state", e.state);
    bytes.push(".clock");
    bytes.f64(e.clock);
    bytes.pop();
    bytes.push(".flow_carry");
    bytes.f64(e.flow_carry);
    bytes.pop();
    if (in.since(7)) {
        bytes.push(".distance_carry");
        bytes.f64(e.distance_carry);
        bytes.pop();
        in.field("last_position", e.last_position);
        in.field("has_last_position", e.has_last_position);
    }
    in.field("next_spawn", e.next_spawn);
    in.field("total_spawned", e.total_spawned);
    in.field("transform", e.transform);
    in.field("velocity", e.velocity);
    bytes.push(".particles");
    const bool ok = read_particles(in, e.particles);
    bytes.pop();
    return ok && !bytes.failed();
}

// Version 3: where the host had put each world collider (ColliderPose).
void read_collider_poses(BinaryReader& in, std::vector<ColliderPose>& poses) {
    ByteReader& bytes = in.bytes();
    bytes.push(".colliders");
    std::uint32_t count = 0;
    if (in.get(count)) {
        if (count > kMaxSceneColliders) {
            bytes.fail("must hold at most " + std::to_string(kMaxSceneColliders) + " colliders", std::to_string(count));
        } else if (bytes.fits(count, kColliderPoseBytes, "colliders")) {
            poses.assign(count, ColliderPose{});
            for (std::uint32_t k = 0; k < count && !bytes.failed(); ++k) {
                bytes.push("[" + std::to_string(k) + "]");
                in.field("from", poses[k].from);
                in.field("to", poses[k].to);
                bytes.pop();
            }
        }
    }
    bytes.pop();
}

}  // namespace

std::vector<Problem> validate(const Snapshot& snapshot) {
    std::vector<Problem> problems = validate(snapshot.scene);
    const double time = snapshot.time;
    if (!std::isfinite(time)) {
        problems.push_back({"time", "must be finite", format_seconds(time)});
    } else if (!(time >= 0.0 && time <= kMaxStateTime)) {
        problems.push_back(
            {"time", "must be in [0, " + std::to_string(std::int64_t(kMaxStateTime)) + "]", format_seconds(time)});
    }
    // resume() gives ids[k] to scene.emitters[k], which the scene's motion and
    // every report follow: a state without its instance, or the reverse,
    // would be read past the end.
    const std::size_t states = snapshot.state.emitters.size(), instances = snapshot.scene.emitters.size();
    if (states != instances) {
        problems.push_back({"state.emitters",
                            "must hold one state per scene instance (" + std::to_string(instances) + ")",
                            std::to_string(states) + " states"});
    }
    // resume() creates the scene's colliders, every one (the scene is valid),
    // and the poses go to them in order.
    const std::size_t poses = snapshot.state.colliders.size(), colliders = snapshot.scene.colliders.size();
    if (poses != 0 && poses != colliders) {
        problems.push_back({"state.colliders",
                            "must hold one pose per scene collider (" + std::to_string(colliders) + ") or none",
                            std::to_string(poses) + " poses"});
    }
    for (Problem& problem : validate(snapshot.state, "state")) problems.push_back(std::move(problem));
    return problems;
}

Snapshot take_snapshot(const SceneDesc& scene, const World& world, double time) {
    return {scene, world.capture_state(), time};
}

std::string encode_snapshot(const Snapshot& snapshot) {
    DescTable table;
    for (const SceneEmitter& e : snapshot.scene.emitters) table.add(e.emitter);
    for (const EmitterState& e : snapshot.state.emitters) table.add(e.desc);
    ByteWriter out;
    BinaryWriter writer(out);
    write_scene(writer, snapshot.scene, table);
    out.f64(snapshot.time);
    out.f64(snapshot.state.accumulator);
    out.u64(snapshot.state.next_ordinal);
    out.u32(static_cast<std::uint32_t>(snapshot.state.emitters.size()));
    for (const EmitterState& e : snapshot.state.emitters) write_state(writer, e, table);
    out.u32(static_cast<std::uint32_t>(snapshot.state.colliders.size()));  // version 4
    for (const ColliderPose& pose : snapshot.state.colliders) writer.put(pose.from), writer.put(pose.to);
    return wrap_payload(snapshot_kind(), out.bytes());
}

Loaded<Snapshot> decode_snapshot(std::string_view bytes, const std::string& file_name, const ReadOptions& options) {
    DiagnosticSink sink(file_name);
    const std::optional<Payload> payload = unwrap_payload(bytes, snapshot_kind(), sink);
    if (!payload) return finish<Snapshot>(sink, std::nullopt);
    ByteReader in(payload->bytes, kHeaderSize);
    BinaryReader reader(in, payload->version);
    Snapshot snapshot;
    std::vector<std::shared_ptr<EmitterDesc>> table;
    if (read_scene(reader, snapshot.scene, table)) {
        in.push("time");
        in.f64(snapshot.time);
        in.pop();
        in.push("state");
        in.push(".accumulator");
        in.f64(snapshot.state.accumulator);
        in.pop();
        in.push(".next_ordinal");
        in.u64(snapshot.state.next_ordinal);
        in.pop();
        in.push(".emitters");
        std::uint32_t count = 0;
        if (in.u32(count)) {
            if (count > kMaxSceneEmitters) {
                in.fail("must hold at most " + std::to_string(kMaxSceneEmitters) + " emitters", std::to_string(count));
            } else if (in.fits(count, kMinEmitterStateBytes, "emitters")) {
                snapshot.state.emitters.reserve(count);
                for (std::uint32_t k = 0; k < count && !in.failed(); ++k) {
                    in.push("[" + std::to_string(k) + "]");
                    EmitterState e;
                    if (read_state(reader, e, table)) snapshot.state.emitters.push_back(std::move(e));
                    in.pop();
                }
            }
        }
        in.pop();
        if (reader.since(4) && !in.failed()) read_collider_poses(reader, snapshot.state.colliders);
        in.pop();
    }
    report_payload(in, sink);
    if (options.validate && !sink.has_errors()) report_problems(validate(snapshot), sink);
    return finish<Snapshot>(sink, std::move(snapshot), payload->generator);
}

Loaded<Snapshot> load_snapshot(const std::filesystem::path& path, const ReadOptions& options) {
    const std::string name = path.string();
    FileContents file = read_mote_file(path);
    if (!file.ok()) {
        DiagnosticSink sink(name);
        sink.error({}, "", "cannot read the file: " + file.error);
        return finish<Snapshot>(sink, std::nullopt);
    }
    return decode_snapshot(file.bytes, name, options);
}

SaveResult save_snapshot(const std::filesystem::path& path, const Snapshot& snapshot) {
    return save_file(path, encode_snapshot(snapshot));
}

BuiltWorld resume(const Snapshot& snapshot, TaskSystem* tasks) {
    std::vector<Problem> problems = validate(snapshot);
    if (!problems.empty()) return {World{}, {}, {}, std::move(problems), {}};
    BuiltWorld built{World{to_world_desc(snapshot.scene.world, tasks)}, {}, {}, {}, {}};
    // The colliders first: the state puts them where the host had them.
    built.colliders = create_colliders(built.world, snapshot.scene, snapshot.time);
    built.problems = built.world.restore_state(snapshot.state, &built.ids);
    if (built.problems.empty()) {
        built.volumes = create_volumes(built.world, snapshot.scene);
        for (const SceneForceField& f : snapshot.scene.force_fields)
            built.world.create_force_field(f.field, f.transform);
    }
    // The links are the scene's wiring, not the state's: set again on the new instances.
    if (built.problems.empty()) built.problems = link_sub_emitters(built.world, snapshot.scene, built.ids);
    return built;
}

}  // namespace mote::io
