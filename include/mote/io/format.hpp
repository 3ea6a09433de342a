#pragma once
/// The two encodings of every Mote file.

namespace mote::io {

enum class Format : unsigned char {
    json,    ///< human-readable, diff-friendly, hand-editable (*.emitter.json, *.scene.json)
    binary,  ///< fast to load, exact, checksummed (*.emitter.bin, *.scene.bin, *.snapshot.bin)
};

}  // namespace mote::io
