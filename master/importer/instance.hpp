// One instance of a loaded FMU. Every call checks the returned status: fmi2Warning is logged,
// anything worse throws FmiCallError naming the instance, the function, the simulation time and
// the unit's last log messages. After fmi2Fatal no instance of the FMU is called again, not even
// by fmi2FreeInstance (FMI 2.0 §2.1.3). Every call is recorded as a UnitCall while it runs, so
// that a unit that crashes or hangs can be named. setReal/getReal/doStep allocate nothing.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "master/importer/fmu.hpp"
#include "master/importer/import_error.hpp"

namespace avcosim::importer {

class Instance {
public:
    // Throws FmiCallError if fmi2Instantiate returns null.
    Instance(std::shared_ptr<Fmu> fmu, std::string instanceName, bool debugLogging = false);
    ~Instance();
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;
    Instance(Instance&& other) noexcept;
    Instance& operator=(Instance&& other) noexcept;

    void setDebugLogging(bool loggingOn, const std::vector<std::string>& categories = {});
    void setupExperiment(double start, std::optional<double> stop = std::nullopt,
                         std::optional<double> tolerance = std::nullopt);
    void enterInitializationMode();
    void exitInitializationMode();

    void setReal(std::span<const unsigned> vrs, std::span<const double> values);
    void getReal(std::span<const unsigned> vrs, std::span<double> values);
    void setInteger(std::span<const unsigned> vrs, std::span<const int> values);
    void getInteger(std::span<const unsigned> vrs, std::span<int> values);
    void setBoolean(std::span<const unsigned> vrs, std::span<const bool> values);
    void getBoolean(std::span<const unsigned> vrs, std::span<bool> values);
    void setString(std::span<const unsigned> vrs, std::span<const std::string> values);
    void getString(std::span<const unsigned> vrs, std::span<std::string> values);

    // Sets a variable from text, parsed by its declared type ("true"/"false"/"1"/"0" for Boolean).
    // Throws ImportError for an unknown name or a value that does not parse.
    void setStart(const std::string& name, const std::string& valueText);

    // fmi2Discard also throws FmiCallError: its message adds the unit's fmi2LastSuccessfulTime and
    // whether it asks to end the simulation (fmi2Terminated); the master does not redo steps.
    void doStep(double t, double h);
    void terminate();
    void reset();

    fmi2FMUstate getState();
    void setState(fmi2FMUstate state);
    void freeState(fmi2FMUstate& state);
    std::vector<char> serializeState(fmi2FMUstate state);
    fmi2FMUstate deserializeState(std::span<const char> bytes);

    double time() const { return time_; }
    const std::string& name() const;
    const std::shared_ptr<Fmu>& fmu() const { return fmu_; }
    fmi2Component component() const { return component_; }  // for raw fmi2* calls
    // Log lines from the FMU's logger, oldest first, at most the last maxMessages.
    const std::vector<std::string>& messages() const;
    static constexpr std::size_t maxMessages = 256;

    struct LogSink;

private:
    void check(fmi2Status status, const char* function);
    std::string failure(fmi2Status status, const char* function, const std::string& detail) const;
    std::string discardDetail();
    // The fmi2* call, recorded while it runs; refused with FmiCallError after fmi2Fatal.
    template <class F, class... Arguments>
    fmi2Status callUnchecked(const char* function, F* f, Arguments... arguments);
    template <class F, class... Arguments>
    void call(const char* function, F* f, Arguments... arguments);
    void release() noexcept;  // fmi2FreeInstance, unless freed, moved from or after fmi2Fatal
    // The function, or ImportError when the FMU leaves it out (allowed where `capability` is false).
    template <class F>
    F* provided(F* function, const char* functionName, const char* capability) const;
    std::vector<int>& booleanBuffer(std::size_t n);

    std::shared_ptr<Fmu> fmu_;
    std::unique_ptr<LogSink> sink_;  // on the heap: the FMU keeps a pointer to it
    fmi2Component component_ = nullptr;
    double time_ = 0.0;
    std::vector<int> booleans_;
};

}  // namespace avcosim::importer
