#include "core/robust/block_structure.hpp"

#include "core/robust/frequency_response.hpp"

#include <algorithm>
#include <stdexcept>

namespace avcosim::robust {

Eigen::Index structureSize(const BlockStructure& blocks) {
    if (blocks.empty()) throw std::invalid_argument("uncertainty structure: no blocks");
    Eigen::Index total = 0;
    for (const auto& b : blocks) {
        if (b.size < 1) throw std::invalid_argument("uncertainty structure: block of size " + std::to_string(b.size));
        total += b.size;
    }
    return total;
}

std::vector<Eigen::Index> blockOffsets(const BlockStructure& blocks) {
    std::vector<Eigen::Index> offsets;
    Eigen::Index at = 0;
    for (const auto& b : blocks) {
        offsets.push_back(at);
        at += b.size;
    }
    return offsets;
}

bool hasRealBlocks(const BlockStructure& blocks) {
    return std::any_of(blocks.begin(), blocks.end(), [](const auto& b) { return b.kind == BlockKind::RepeatedReal; });
}

bool hasComplexBlocks(const BlockStructure& blocks) {
    return std::any_of(blocks.begin(), blocks.end(), [](const auto& b) { return b.kind == BlockKind::ComplexFull; });
}

double perturbationSize(const Eigen::MatrixXcd& delta, const BlockStructure& blocks) {
    const auto offsets = blockOffsets(blocks);
    double largest = 0.0;
    for (std::size_t i = 0; i < blocks.size(); ++i)
        largest = std::max(largest, maxSingularValue(delta.block(offsets[i], offsets[i], blocks[i].size, blocks[i].size)));
    return largest;
}

}  // namespace avcosim::robust
