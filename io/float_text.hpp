// A float32 as the shortest text that reads back to the same float, byte for byte what
// std::to_chars(first, last, value) writes (the mesh files' coordinates), at several times its
// speed: libstdc++'s shortest conversion took a third of an OBJ export's processor time. Written
// whole here, since the libc++ of Debian's Emscripten has no floating-point to_chars.
#pragma once

namespace anygeo {

// Writes at most 15 characters at `out` and returns the end.
char* write_shortest(float value, char* out);

}  // namespace anygeo
