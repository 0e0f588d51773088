# emerald — build, test and install targets.
#   make                 build ./emerald
#   make check           build and run the whole test suite (prove, TAP)
#   make check SAN=1     the same with AddressSanitizer + UndefinedBehaviorSanitizer
#   make install         PREFIX=/usr/local by default
#   make golden-check    render golden/cases.txt and compare with golden/images/
#   make golden-update   re-render the approved images of golden/images/ (on purpose)
#   make fuzz            build the libFuzzer targets of tests/fuzz/ with clang and run each
#                        for FUZZ_SECONDS (60) seconds; needs `install-deps.sh --fuzz`
#   make ao-check        the AO error table against a ray-traced reference (issue 13);
#                        AO_REAL=1 adds the real assets' cases (Sponza: minutes more)
#   make valgrind        a short render under valgrind; fails on a definite leak or an
#                        invalid access outside the GL driver (tests/valgrind.supp)
#   make farm-check      a one-node Slurm cluster on localhost renders job arrays through
#                        scripts/render-slurm.sh; needs `install-deps.sh --farm`

CC      ?= cc
PREFIX  ?= /usr/local
PKGS    := epoxy assimp cglm libpng egl OpenEXR libmurmurhash
VERSION := $(shell cat VERSION)

ifeq ($(SAN),1)
BUILD   := build-san
SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
OPT     := -O1
else
BUILD   := build
SANFLAGS :=
OPT     := -O2
endif

RENDERER_DIRS := renderer renderer/util renderer/scene renderer/gpu renderer/files renderer/batch
CPPFLAGS += $(RENDERER_DIRS:%=-I%) -Icli -I$(BUILD) -I/usr/include/stb -DEM_VERSION='"$(VERSION)"' \
            $(shell pkg-config --cflags $(PKGS))
CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra -Werror \
           $(OPT) -g $(SANFLAGS) -MMD -MP
LDFLAGS += $(SANFLAGS) -Wl,--as-needed
LDLIBS  += $(shell pkg-config --libs $(PKGS)) -lstb -lpthread -lm

RENDERER_SRC := $(wildcard $(RENDERER_DIRS:%=%/*.c))
CLI_SRC      := $(wildcard cli/*.c)
SHADERS      := renderer/gpu/shader_shared.h $(sort $(wildcard shaders/*.glsl))
TEST_SRC     := $(wildcard tests/unit/test_*.c)
FUZZ_TARGETS := scene framespec model

RENDERER_OBJ := $(RENDERER_SRC:%.c=$(BUILD)/%.o) $(BUILD)/shaders_embedded.o
CLI_OBJ      := $(CLI_SRC:%.c=$(BUILD)/%.o)
CLI_LIB_OBJ  := $(filter-out $(BUILD)/cli/main.o,$(CLI_OBJ))
TEST_BIN     := $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/%)
LIB          := $(BUILD)/libemerald.a
FUZZ_ENTRY_OBJ := $(FUZZ_TARGETS:%=$(BUILD)/tests/fuzz/fuzz_%.o)

ifeq ($(SAN),1)
TARGET := $(BUILD)/emerald
else
TARGET := emerald
endif

.PHONY: all check unit install clean deps demo golden-check golden-update bench fuzz valgrind \
        farm-check ao-check
all: $(TARGET)

$(TARGET): $(BUILD)/cli/main.o $(CLI_LIB_OBJ) $(LIB)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(LIB): $(RENDERER_OBJ)
	rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

# Shaders are compiled into the binary so that it runs from any folder.
$(BUILD)/embed_shaders: tools/embed_shaders.c
	@mkdir -p $(dir $@)
	$(CC) -std=c11 -Wall -Wextra -Werror -O1 -o $@ $<

$(BUILD)/shaders_embedded.c: $(BUILD)/embed_shaders $(SHADERS)
	$(BUILD)/embed_shaders $@ $(SHADERS)

$(BUILD)/shaders_embedded.o: $(BUILD)/shaders_embedded.c
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(BUILD)/tests/%: tests/unit/%.c $(CLI_LIB_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -Itests $(LDFLAGS) -o $@ $(filter %.c %.o %.a,$^) $(LDLIBS)

# The fuzz targets' entry points compiled by $(CC), each under its own name, so that one
# test links all three and replays tests/fuzz/corpus/ and tests/fuzz/regressions/ through
# them in `make check` (and under the sanitizers in `make check SAN=1`), without clang.
$(BUILD)/tests/fuzz/fuzz_%.o: tests/fuzz/fuzz_%.c
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -DLLVMFuzzerTestOneInput=em_fuzz_$* -c -o $@ $<

$(BUILD)/tests/test_fuzz_regressions: tests/unit/test_fuzz_regressions.c $(FUZZ_ENTRY_OBJ) \
                                      $(CLI_LIB_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -Itests $(LDFLAGS) -o $@ $(filter %.c %.o %.a,$^) $(LDLIBS)

# The ray-traced AO reference (tests/ao) that test_ao asserts against and ao-check prints.
AO_OBJ := $(BUILD)/tests/ao/ao_reference.o $(BUILD)/tests/ao/ao_cases.o

$(BUILD)/tests/test_ao: tests/unit/test_ao.c $(AO_OBJ) $(CLI_LIB_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -Itests -Itests/ao $(LDFLAGS) -o $@ $(filter %.c %.o %.a,$^) $(LDLIBS)

$(BUILD)/tests/test_ao_resolution: tests/unit/test_ao_resolution.c $(AO_OBJ) $(CLI_LIB_OBJ) $(LIB)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -Itests -Itests/ao $(LDFLAGS) -o $@ $(filter %.c %.o %.a,$^) $(LDLIBS)

$(BUILD)/ao_check: tests/ao/ao_check.c $(AO_OBJ) $(LIB)
	$(CC) $(CPPFLAGS) $(CFLAGS) -Itests/ao $(LDFLAGS) -o $@ $(filter %.c %.o %.a,$^) $(LDLIBS)

# A benchmark, not a test: the error table of every AO method and case (README).
ao-check: $(TARGET) $(BUILD)/ao_check
	EMERALD=$(abspath $(TARGET)) $(BUILD)/ao_check

unit: $(TEST_BIN)

# The test command of the README. EMERALD names the binary under test for tests/cli.
check: $(TARGET) $(TEST_BIN)
	EMERALD=$(abspath $(TARGET)) BUILD=$(abspath $(BUILD)) prove -f $(TEST_BIN) tests/cli/*.t

# Speed ratios measured in one run (bench/run.sh), kept in bench/results/.
bench: $(TARGET)
	EMERALD=$(abspath $(TARGET)) sh bench/run.sh

deps:
	sh scripts/install-deps.sh

# ---------------------------------------------------------------- fuzzing (clang only)
# Only the modules the targets exercise are built, with clang's libFuzzer, ASan and UBSan;
# nothing else in the build depends on clang. New corpus entries go to
# build-fuzz/corpus/TARGET (the seeds in tests/fuzz/corpus/ stay as they are); a crash is
# written to build-fuzz/artifacts/TARGET/ and stops the run. A crashing input, once
# fixed, belongs in tests/fuzz/regressions/TARGET/, which `make check` replays.
FUZZ_CC      ?= clang
FUZZ_SECONDS ?= 60
FUZZ_BUILD   := build-fuzz
FUZZ_FLAGS   := -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
                -fno-omit-frame-pointer
FUZZ_LIB_SRC := renderer/util/error.c renderer/util/util.c renderer/scene/scene.c \
                renderer/scene/assets.c renderer/scene/model_guard.c \
                renderer/scene/material_rules.c renderer/scene/texture_decode.c \
                renderer/scene/texture_lookup.c renderer/files/timing.c cli/framespec.c \
                cli/sanitizer_options.c
FUZZ_LIB_OBJ := $(FUZZ_LIB_SRC:%.c=$(FUZZ_BUILD)/%.o)
FUZZ_BIN     := $(FUZZ_TARGETS:%=$(FUZZ_BUILD)/fuzz_%)
FUZZ_RUN     := -max_total_time=$(FUZZ_SECONDS) -timeout=10 -print_final_stats=1

$(FUZZ_BUILD)/%.o: %.c
	@command -v $(FUZZ_CC) >/dev/null || \
	    { echo "make fuzz: $(FUZZ_CC) not found; run: sh scripts/install-deps.sh --fuzz" >&2; exit 1; }
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(RENDERER_DIRS:%=-I%) -Icli -I/usr/include/stb $(shell pkg-config --cflags assimp) \
	    -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra -Werror -O1 -g \
	    $(FUZZ_FLAGS) -MMD -MP -c -o $@ $<

# kept between runs: they are only reached through the pattern rule below
.SECONDARY: $(FUZZ_LIB_OBJ) $(FUZZ_TARGETS:%=$(FUZZ_BUILD)/tests/fuzz/fuzz_%.o)

$(FUZZ_BUILD)/fuzz_%: $(FUZZ_BUILD)/tests/fuzz/fuzz_%.o $(FUZZ_LIB_OBJ)
	$(FUZZ_CC) $(FUZZ_FLAGS) -o $@ $^ $(shell pkg-config --libs assimp) -lstb -lm

fuzz: $(FUZZ_BIN)
	@for target in $(FUZZ_TARGETS); do \
	    mkdir -p $(FUZZ_BUILD)/corpus/$$target $(FUZZ_BUILD)/artifacts/$$target && \
	    echo "fuzz: $$target for $(FUZZ_SECONDS) s" && \
	    $(FUZZ_BUILD)/fuzz_$$target $(FUZZ_RUN) -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$target/ \
	        $(FUZZ_BUILD)/corpus/$$target tests/fuzz/corpus/$$target \
	        tests/fuzz/regressions/$$target || exit 1; \
	done

# ---------------------------------------------------------------- valgrind (not in check)
# Memcheck of a two-frame render of the demo scene. Only the GL driver's own allocations
# and accesses (Mesa, LLVM, EGL) are suppressed (tests/valgrind.supp, README); any other
# error or definite leak makes valgrind, and so the target, fail.
VALGRIND_FLAGS := --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=99 \
                  --suppressions=tests/valgrind.supp --num-callers=40

valgrind: $(TARGET)
	@[ "$(SAN)" != 1 ] || { echo "make valgrind: not with SAN=1 (ASan and valgrind exclude each other)" >&2; exit 1; }
	@mkdir -p $(BUILD)/valgrind
	valgrind $(VALGRIND_FLAGS) ./$(TARGET) render scenes/demo.txt -s 64x36 -f 0-1 \
	    -o $(BUILD)/valgrind/v_#.png

# A real Slurm run (scripts/farm-check.sh): munged, slurmctld and slurmd on localhost with
# a generated configuration in a temporary folder; `--array=0-3` and `--array=1-4` jobs of
# scripts/render-slurm.sh must write the bytes of a serial run. Daemons always stopped.
farm-check: $(TARGET)
	EMERALD=$(abspath $(TARGET)) sh scripts/farm-check.sh

demo: $(TARGET)
	./$(TARGET) render scenes/demo.txt -f 0-239 -o out/demo/frame_####.png

# The golden-image suite (golden/README.md): check renders every case of golden/cases.txt
# into $(BUILD)/golden/ and compares it with the approved image, writing report.html there
# on a failure; update re-renders the approved images, to be looked at before committing.
golden-check: $(TARGET)
	EMERALD=$(abspath $(TARGET)) GOLDEN_OUT=$(abspath $(BUILD))/golden sh scripts/golden.sh check

golden-update: $(TARGET)
	EMERALD=$(abspath $(TARGET)) GOLDEN_OUT=$(abspath $(BUILD))/golden sh scripts/golden.sh update

install: $(TARGET)
	install -D -m 755 $(TARGET) $(DESTDIR)$(PREFIX)/bin/emerald
	install -D -m 644 man/emerald.1 $(DESTDIR)$(PREFIX)/share/man/man1/emerald.1
	install -D -m 644 man/emerald-scene.5 $(DESTDIR)$(PREFIX)/share/man/man5/emerald-scene.5

clean:
	rm -rf build build-san build-fuzz emerald

-include $(wildcard $(BUILD)/*/*/*/*.d $(BUILD)/*/*/*.d $(BUILD)/*/*.d $(BUILD)/*.d $(FUZZ_BUILD)/*/*/*/*.d \
                    $(FUZZ_BUILD)/*/*/*.d $(FUZZ_BUILD)/*/*.d)
