#pragma once
// A seeded corpus of scenes that no method was tuned for (docs/liveness.md): rings of every
// shipped shape and of mixtures at several densities, outlines whose local origin is far from
// their centre, very long bodies, mixed top speeds in one scene, swaps of two and of four groups,
// crossings among pillars, every heading policy. The recipe list is fixed; the seed draws each
// scene's counts, densities, shapes, speeds and outline offsets, so another seed gives other
// scenes. Deterministic: the same seed and count give byte-identical files.
//
// Written as DIR/<index>_<family>.json scenarios, the outlines they use in DIR/shapes/ (the
// shipped ones copied, plus derived outlines: shifted origins, an articulated bus, a 55 m hull, a
// crescent robot) and DIR/corpus.json, the index. Every scene is loaded with load_scenario before
// it is written (a ring too tight for its outlines is widened until it is valid).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace matrvo {

struct CorpusOptions {
    std::uint64_t seed = 1;
    int count = 50;                        // scenes; the recipes repeat with new draws past 50
    std::filesystem::path shipped_shapes;  // the shipped outlines (assets/shapes)
};

struct CorpusEntry {
    std::string file;  // relative to the corpus directory
    std::string
        family;  // ring, ring_mix, ring_offset, ring_long, mixed_speeds, swap2, swap4, pillars
    std::string heading_policy;
    std::size_t agents = 0;
    double spacing =
        0.0;  // rings: neighbouring origins' chord / widest body (disc diameter); else 0
};

// The recipe families, in the order of the fixed list.
std::vector<std::string> corpus_families();

// Writes the corpus into `dir` (created if missing; files written atomically) and returns the
// index it also writes to dir/corpus.json. Throws InputError on an unwritable directory and on
// a directory that is not empty (nothing in it is touched).
std::vector<CorpusEntry> write_corpus(const std::filesystem::path& dir,
                                      const CorpusOptions& options);

// Reads dir/corpus.json back (InputError naming the file when malformed).
std::vector<CorpusEntry> read_corpus_index(const std::filesystem::path& dir);

}  // namespace matrvo
