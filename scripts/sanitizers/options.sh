# The sanitizer options every test run of an instrumented tree uses, sourced
# by scripts/test.sh (its sanitizer stage) and scripts/soak.sh; harmless for
# an uninstrumented tree, which reads none of them. Each suppression file
# gives its entries' reasons.
sanitizer_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$sanitizer_root/scripts/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$sanitizer_root/scripts/sanitizers/ubsan.supp"
unset sanitizer_root
