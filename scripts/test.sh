#!/usr/bin/env bash
# Set up, build, and run every test (unit, conformance of every FMU, master end to end).
#
# --sanitize: the sanitizer build instead (scripts/sanitize-build.sh: Clang, AddressSanitizer and
# UndefinedBehaviorSanitizer, every finding fatal) and under it the tests of what takes input from
# outside or runs in the master's process: the conformance and unit tests of every kind of unit,
# the FMI layer, the core libraries the units run on (lti, signal, adaptive, plant), the importer
# (foreign FMUs included) and the master's grid, SSD reader and CSV recorder, and the replay of
# every fuzz target's corpus and regression inputs; then each fuzz target runs for 5 s
# (scripts/fuzz.sh). Left to the normal run, to keep CI well under 30 minutes: whatever needs the
# robust numerics compiled with the sanitizers (minutes more of compiling SLICOT wrappers, D-K and
# mu code): the robust and comparison tests, the avcosim command and its end-to-end tests, the
# robust controllers (LtiControllers with other resources: the LtiController's tests cover their
# code) and the design record target (scripts/fuzz.sh design_record fuzzes it on request).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${AVCOSIM_BUILD_DIR:-$root/build}
if [ "${1:-}" != "--sanitize" ]; then
  "$root/scripts/build.sh"
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
  exit 0
fi

sanitize=${AVCOSIM_SANITIZE_BUILD_DIR:-$root/build-sanitize}
targets=(ThreeCartPlant_fmu DisturbanceSource_fmu LtiController_fmu NlmsIdentifier_fmu FxlmsController_fmu
         FeedbackFxlmsController_fmu RlsFeedforwardController_fmu ConformanceProbe_fmu
         conformance importer_tests fmi_tests test_foreign_importer test_master_base
         test_adaptive_units test_lti_controller test_lti signal_tests
         plant_model_tests plant_unit_tests plant_fmu_tests plant_allocation_tests
         adaptive_fir_test adaptive_identification_test adaptive_rls_numerics_test adaptive_control_test
         adaptive_divergence_test adaptive_transform_domain_test)
"$root/scripts/sanitize-build.sh" avcosim_fuzz_support
read -r -a fuzz_targets <<< "$(sed -n 's/^AVCOSIM_FUZZ_TARGETS:INTERNAL=//p' "$sanitize/CMakeCache.txt" | tr ';' ' ' |
                              sed 's/\bdesign_record\b//')"
"$root/scripts/sanitize-build.sh" "${targets[@]}" "${fuzz_targets[@]/#/fuzz_}"
# Every test but those of the targets not built above.
others='^(robust|robust_study|comparison)\.|\.schema$|\.generated_schema$|\.model_description$|^master_(cli|closed_loop.*)$|^foreign_fmu_cli$'
others+='|^(Hinf|Mu|MixedMu)[A-Za-z]*Controller\.conformance$|^fuzz\.design_record$'
# Resident memory says nothing about leaks under ASan (freed memory waits in its quarantine), so
# the conformance suite's memory growth check is left out; LeakSanitizer checks every test instead.
export GTEST_FILTER='-*ThousandInstantiateFreeCyclesDoNotGrow*'
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
ctest --test-dir "$sanitize" --output-on-failure -j"$(nproc)" --timeout 600 -E "$others"
"$root/scripts/fuzz.sh" --seconds 5 "${fuzz_targets[@]}"
