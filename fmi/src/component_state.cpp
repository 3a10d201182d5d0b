// FMU state of a Component: one byte format serves fmi2GetFMUstate / fmi3GetFMUState (kept in
// memory) and fmi2SerializeFMUstate / fmi3SerializeFMUState (handed out). Layout, all native-endian:
//   magic[8] "AVCSTAT1" | u64 total size | u64 GUID length, GUID bytes |
//   u16 phase | u8 unit state | u8 outputs stale | u8 stop defined | u8 tolerance defined |
//   (flags 0 or 1; the unit state one the phase allows)
//   f64 start, stop, tolerance, time, last successful time (finite; start <= last successful <= time) |
//   u64 variable count, then per variable: u8 type, value (f64 | i32 | u8 | u64 length + bytes) |
//   u64 unit byte count, the unit's saveState bytes.
#include <cstring>
#include <variant>

#include "fmi/src/component.hpp"
#include "fmi/src/guarded_call.hpp"

namespace avcosim::fmi {

namespace {
constexpr char magic[8] = {'A', 'V', 'C', 'S', 'T', 'A', 'T', '1'};
constexpr std::size_t sizeOffset = sizeof magic;

// The phases an instance can be saved in: never fatal, and never the two it does not enter.
bool restorablePhase(std::uint16_t code) {
    const auto phase = static_cast<Phase>(code);
    return phaseName(phase) != "?" && phase != Phase::fatal && phase != Phase::stepInProgress &&
           phase != Phase::stepCanceled;
}
}  // namespace

struct Component::Decoded {
    Phase phase = Phase::instantiated;
    UnitState unitState = UnitState::fresh;
    bool outputsStale = false, stopTimeDefined = false, toleranceDefined = false;
    double startTime = 0, stopTime = 0, tolerance = 0, time = 0, lastSuccessfulTime = 0;
    std::vector<std::variant<double, int, bool, std::string>> values;
    const char* unitBytes = nullptr;
    std::size_t unitSize = 0;
};

Snapshot* Component::saveSnapshot(Snapshot* reuse) {
    StateWriter out;
    out.bytes(magic, sizeof magic);
    out.value(std::uint64_t{0});  // total size, patched below
    out.text(info_.guid);
    out.value(static_cast<std::uint16_t>(phase_));
    out.value(static_cast<std::uint8_t>(unitState_));
    out.value(static_cast<std::uint8_t>(outputsStale_));
    out.value(static_cast<std::uint8_t>(stopTimeDefined_));
    out.value(static_cast<std::uint8_t>(toleranceDefined_));
    for (const double d : {startTime_, stopTime_, tolerance_, time_, lastSuccessfulTime_}) out.value(d);
    out.value(static_cast<std::uint64_t>(registry_.variables().size()));
    for (const Variable& v : registry_.variables()) {
        out.value(static_cast<std::uint8_t>(v.type));
        switch (v.type) {
        case Type::Real: out.value(*static_cast<const double*>(v.storage)); break;
        case Type::Integer: out.value(static_cast<std::int32_t>(*static_cast<const int*>(v.storage))); break;
        case Type::Boolean: out.value(static_cast<std::uint8_t>(*static_cast<const bool*>(v.storage))); break;
        case Type::String: out.text(*static_cast<const std::string*>(v.storage)); break;
        }
    }
    StateWriter unitBytes;
    if (unitState_ != UnitState::fresh) unit_->saveState(unitBytes);
    out.value(static_cast<std::uint64_t>(unitBytes.buffer.size()));
    out.bytes(unitBytes.buffer.data(), unitBytes.buffer.size());
    const auto total = static_cast<std::uint64_t>(out.buffer.size());
    std::memcpy(out.buffer.data() + sizeOffset, &total, sizeof total);

    if (reuse != nullptr) {
        reuse->bytes = std::move(out.buffer);
        return reuse;
    }
    auto snapshot = std::make_unique<Snapshot>(Snapshot{std::move(out.buffer)});
    snapshots_.insert(snapshot.get());
    return snapshot.release();
}

Component::Decoded Component::decode(const char* bytes, std::size_t size) const {
    const auto corrupt = [&](const std::string& what) { return CallRejected("FMU state rejected: " + what); };
    if (bytes == nullptr) throw corrupt("no bytes");
    if (size < sizeof magic + sizeof(std::uint64_t) || std::memcmp(bytes, magic, sizeof magic) != 0)
        throw corrupt("not an avcosim FMU state (bad magic header)");
    std::uint64_t total = 0;
    std::memcpy(&total, bytes + sizeOffset, sizeof total);
    if (total != size)
        throw corrupt("it says " + std::to_string(total) + " bytes but " + std::to_string(size) + " were given");
    try {
        StateReader in(bytes, size);
        char header[sizeof magic + sizeof total];
        in.bytes(header, sizeof header);
        std::string guid;
        in.text(guid);
        if (guid != info_.guid) throw corrupt("it belongs to GUID " + guid + ", this unit is " + info_.guid);
        Decoded d;
        std::uint16_t phase = 0;
        std::uint8_t unitState = 0;
        in.value(phase);
        in.value(unitState);
        in.value(d.outputsStale);
        in.value(d.stopTimeDefined);
        in.value(d.toleranceDefined);
        if (!restorablePhase(phase)) throw corrupt("unknown state code " + std::to_string(phase));
        if (unitState > static_cast<std::uint8_t>(UnitState::stale))
            throw corrupt("unknown unit state code " + std::to_string(unitState));
        d.phase = static_cast<Phase>(phase);
        d.unitState = static_cast<UnitState>(unitState);
        // A unit is built (initialized) from exitInitializationMode on, and only initialization
        // mode changes its parameters (stale); an error may come at any point.
        const bool consistent = d.phase == Phase::initializationMode || d.phase == Phase::error ||
                                (d.phase == Phase::instantiated ? d.unitState == UnitState::fresh
                                                                : d.unitState == UnitState::initialized);
        if (!consistent)
            throw corrupt("unit state code " + std::to_string(unitState) + " cannot go with state " +
                          std::string(fmi::phaseName(d.phase, version_)));
        for (double* field : {&d.startTime, &d.stopTime, &d.tolerance, &d.time, &d.lastSuccessfulTime}) in.value(*field);
        if (d.lastSuccessfulTime < d.startTime || d.lastSuccessfulTime > d.time ||
            (d.stopTimeDefined && d.stopTime < d.startTime) || (d.toleranceDefined && !(d.tolerance > 0.0)))
            throw corrupt("its times do not fit together (start " + std::to_string(d.startTime) + ", time " +
                          std::to_string(d.time) + ", last successful " + std::to_string(d.lastSuccessfulTime) +
                          ", stop " + std::to_string(d.stopTime) + ", tolerance " + std::to_string(d.tolerance) + ")");
        std::uint64_t count = 0;
        in.value(count);
        const auto& variables = registry_.variables();
        if (count != variables.size())
            throw corrupt("it holds " + std::to_string(count) + " variables, this unit has " +
                          std::to_string(variables.size()));
        d.values.reserve(variables.size());
        for (const Variable& v : variables) {
            std::uint8_t type = 0;
            in.value(type);
            if (type != static_cast<std::uint8_t>(v.type)) throw corrupt("the type of '" + v.spec.name + "' differs");
            switch (v.type) {
            case Type::Real: {
                double x = 0;
                in.value(x);
                d.values.emplace_back(x);
                break;
            }
            case Type::Integer: {
                std::int32_t x = 0;
                in.value(x);
                d.values.emplace_back(static_cast<int>(x));
                break;
            }
            case Type::Boolean: {
                bool x = false;
                in.value(x);
                d.values.emplace_back(x);
                break;
            }
            case Type::String: {
                std::string x;
                in.text(x);
                d.values.emplace_back(std::move(x));
                break;
            }
            }
        }
        std::uint64_t unitSize = 0;
        in.value(unitSize);
        if (unitSize != in.remaining())
            throw corrupt("the unit's part says " + std::to_string(unitSize) + " bytes but " +
                          std::to_string(in.remaining()) + " remain");
        d.unitBytes = bytes + (size - in.remaining());
        d.unitSize = in.remaining();
        return d;
    } catch (const UnitError& e) {
        throw corrupt(e.what());
    }
}

void Component::applyValues(const Decoded& d) {
    const auto& variables = registry_.variables();
    for (std::size_t i = 0; i < variables.size(); ++i) {
        void* storage = variables[i].storage;
        std::visit(
            [storage](const auto& value) { *static_cast<std::decay_t<decltype(value)>*>(storage) = value; },
            d.values[i]);
    }
}

bool Component::sameFixedValues(const Decoded& d) const {
    const auto& variables = registry_.variables();
    for (std::size_t i = 0; i < variables.size(); ++i) {
        const Variability v = variables[i].spec.variability;
        if (v != Variability::fixed && v != Variability::constant) continue;
        const bool same = std::visit(
            [&](const auto& value) { return *static_cast<const std::decay_t<decltype(value)>*>(variables[i].storage) == value; },
            d.values[i]);
        if (!same) return false;
    }
    return true;
}

void Component::restoreSnapshot(const Snapshot* snapshot) {
    const Decoded d = decode(snapshot->bytes.data(), snapshot->bytes.size());
    try {
        if (d.unitState == UnitState::fresh) {
            rebuildUnit(false);
            applyValues(d);
        } else if (unitState_ == UnitState::initialized && sameFixedValues(d)) {
            applyValues(d);
        } else {
            // The unit's internal model was built from other parameters: build it from the saved ones.
            rebuildUnit(false);
            applyValues(d);
            unit_->initialize(*this, d.startTime);
            applyValues(d);
        }
        if (d.unitState != UnitState::fresh) {
            StateReader in(d.unitBytes, d.unitSize);
            unit_->loadState(in);
            if (!in.atEnd()) throw UnitError("the unit's loadState left saved bytes unread");
        }
    } catch (...) {
        // The unit may hold part of the saved state: nothing may run on it, so it starts over
        // from its start values (the error state that follows allows a reset or another restore).
        rebuildUnit(false);
        unitState_ = UnitState::fresh;
        throw;
    }
    unitState_ = d.unitState;
    outputsStale_ = d.outputsStale;
    stopTimeDefined_ = d.stopTimeDefined;
    toleranceDefined_ = d.toleranceDefined;
    startTime_ = d.startTime;
    stopTime_ = d.stopTime;
    tolerance_ = d.tolerance;
    time_ = d.time;
    lastSuccessfulTime_ = d.lastSuccessfulTime;
    phase_ = d.phase;
}

const Snapshot& Component::checkedSnapshot(const void* state) const {
    auto* snapshot = static_cast<Snapshot*>(const_cast<void*>(state));
    if (state == nullptr || snapshots_.count(snapshot) == 0)
        throw CallRejected("the FMU state pointer was not made by this instance or was freed");
    return *snapshot;
}

void Component::getFmuState(void** state) {
    requireOut(state, "FMU state");
    Snapshot* reuse = *state != nullptr ? const_cast<Snapshot*>(&checkedSnapshot(*state)) : nullptr;
    *state = saveSnapshot(reuse);
}

void Component::setFmuState(const void* state) { restoreSnapshot(&checkedSnapshot(state)); }

void Component::freeFmuState(void** state) {
    requireOut(state, "FMU state");
    if (*state == nullptr) return;
    auto* snapshot = const_cast<Snapshot*>(&checkedSnapshot(*state));
    snapshots_.erase(snapshot);
    delete snapshot;
    *state = nullptr;
}

std::size_t Component::serializedFmuStateSize(const void* state) const { return checkedSnapshot(state).bytes.size(); }

void Component::serializeFmuState(const void* state, void* bytes, std::size_t size) const {
    const Snapshot& snapshot = checkedSnapshot(state);
    requireOut(bytes, "serializedState");
    if (size < snapshot.bytes.size())
        throw CallRejected("buffer of " + std::to_string(size) + " bytes is smaller than the " +
                           std::to_string(snapshot.bytes.size()) + " the state needs");
    std::memcpy(bytes, snapshot.bytes.data(), snapshot.bytes.size());
}

void* Component::deserializeFmuState(const void* bytes, std::size_t size) {
    requireOut(bytes, "serializedState");
    const char* first = static_cast<const char*>(bytes);
    decode(first, size);  // rejects bad bytes now rather than when the state is set
    auto snapshot = std::make_unique<Snapshot>(Snapshot{std::vector<char>(first, first + size)});
    snapshots_.insert(snapshot.get());
    return snapshot.release();
}

}  // namespace avcosim::fmi
