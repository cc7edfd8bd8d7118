#pragma once
#include <cstdint>
#include <string>

#include "coast/particle_blocks.h"
#include "coast/particle_files.h"

namespace coast::post {

// Type and mk of every particle id, from Part_Head.ibi4, a Case.xml or (last resort) the type counts.
class CaseBlocks {
public:
    // -filexml wins when given; else data/Part_Head.ibi4; else the counts of `root` (mk then unknown).
    static CaseBlocks load(const std::string& dirData, const std::string& fileXml, const PartRootInfo& root);
    static CaseBlocks fromBlocks(MkBlockList b, std::string source);

    const MkBlockList& blocks() const { return blocks_; }
    bool hasMk() const { return hasMk_; }
    const std::string& source() const { return source_; }
    // Ids beyond every block (inlet-created particles) count as fluid of the last fluid block.
    ParticleType typeOf(uint32_t id) const;
    uint32_t mkOf(uint32_t id) const;

private:
    MkBlockList blocks_;
    bool hasMk_ = true;
    std::string source_;
    const MkBlock* lastFluid_ = nullptr;
};

// typeOf / mkOf of CaseBlocks for ids asked in file order, which come in long runs of one block: it
// remembers the last block found, so most ids cost one comparison instead of a binary search.
class BlockLookup {
public:
    explicit BlockLookup(const CaseBlocks& b) : blocks_(b) {}
    ParticleType typeOf(uint32_t id) {
        const MkBlock* b = find(id);
        return b ? b->type : blocks_.typeOf(id);
    }
    uint32_t mkOf(uint32_t id) {
        const MkBlock* b = find(id);
        return b ? b->mk : blocks_.mkOf(id);
    }
    // The ids first..first+count-1 around id that share its type and mk: its block (an id beyond every
    // block: itself alone).
    void runOf(uint32_t id, uint32_t& first, uint32_t& count) {
        const MkBlock* b = find(id);
        first = b ? b->begin : id;
        count = b ? b->count : 1;
    }

private:
    const MkBlock* find(uint32_t id) {
        if (last_ && id - last_->begin < last_->count) return last_;
        if (const MkBlock* b = blocks_.blocks().findById(id)) last_ = b;
        else return nullptr;
        return last_;
    }
    const CaseBlocks& blocks_;
    const MkBlock* last_ = nullptr;
};

}  // namespace coast::post
