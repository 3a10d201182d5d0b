#include "fmu_controllers/lti_controller/shared_controller_models.hpp"

#include "core/lti/state_space_json.hpp"

#include <deque>
#include <mutex>
#include <string>

namespace avcosim::units {
namespace {

// Bounds on what the process keeps: a few controllers, a few step sizes each (an importer
// rarely uses more; the oldest goes first).
constexpr std::size_t kModelsKept = 16;
constexpr std::size_t kMapsKeptPerModel = 4;

struct Entry {
    std::string text;  // the file's content the model was parsed from
    std::shared_ptr<const lti::StateSpace> model;
    std::deque<std::shared_ptr<const lti::HeldInputMap>> maps;
};

std::mutex mutex;
std::deque<Entry> entries;

template <typename Queue, typename Item>
void keepNewest(Queue& queue, Item item, std::size_t bound) {
    if (queue.size() == bound) queue.pop_front();
    queue.push_back(std::move(item));
}

}  // namespace

std::shared_ptr<const lti::StateSpace> sharedControllerModel(const std::filesystem::path& file) {
    // Known by content, not by name or time stamp: a file rewritten in place within the file
    // system's time-stamp granularity is still read again. Reading is cheap; parsing is not.
    std::string text = lti::readStateSpaceText(file);
    const std::scoped_lock lock(mutex);
    for (const Entry& e : entries)
        if (e.text == text) return e.model;
    auto model = std::make_shared<const lti::StateSpace>(lti::parseStateSpaceJson(text, file.string()));
    keepNewest(entries, Entry{std::move(text), model, {}}, kModelsKept);
    return model;
}

std::shared_ptr<const lti::HeldInputMap> sharedStepMap(const std::shared_ptr<const lti::StateSpace>& model, double h) {
    const std::scoped_lock lock(mutex);
    Entry* owner = nullptr;
    for (Entry& e : entries)
        if (e.model == model) owner = &e;
    if (owner)
        for (const auto& map : owner->maps)
            if (map->isFor(h)) return map;
    auto map = std::make_shared<const lti::HeldInputMap>(lti::heldInputMap(*model, h));
    if (owner) keepNewest(owner->maps, map, kMapsKeptPerModel);
    return map;
}

}  // namespace avcosim::units
