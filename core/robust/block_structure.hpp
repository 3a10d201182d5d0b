// Structure of a block-diagonal uncertainty Delta = diag(Delta_1, ..., Delta_k) as seen by the
// structured singular value: each block is a complex full square matrix or a real scalar
// repeated along the diagonal (delta * I).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace avcosim::robust {

enum class BlockKind { ComplexFull, RepeatedReal };

struct UncertaintyBlock {
    BlockKind kind = BlockKind::ComplexFull;
    int size = 1;  // ComplexFull: size x size; RepeatedReal: multiplicity of the scalar
};

using BlockStructure = std::vector<UncertaintyBlock>;

// Sum of the block sizes (the dimension of Delta). Throws std::invalid_argument for an empty
// structure or a block of size < 1.
Eigen::Index structureSize(const BlockStructure& blocks);

// Row/column where each block starts in Delta.
std::vector<Eigen::Index> blockOffsets(const BlockStructure& blocks);

bool hasRealBlocks(const BlockStructure& blocks);
bool hasComplexBlocks(const BlockStructure& blocks);

// Largest singular value over the blocks: the size of a structured perturbation.
double perturbationSize(const Eigen::MatrixXcd& delta, const BlockStructure& blocks);

}  // namespace avcosim::robust
