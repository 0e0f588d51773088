# emerald — build, test and install targets.
#   make                 build ./emerald
#   make check           build and run the whole test suite (prove, TAP)
#   make check SAN=1     the same with AddressSanitizer + UndefinedBehaviorSanitizer
#   make install         PREFIX=/usr/local by default
#   make golden-check    render golden/cases.txt and compare with golden/images/
#   make golden-update   re-render the approved images of golden/images/ (on purpose)

CC      ?= cc
PREFIX  ?= /usr/local
PKGS    := epoxy assimp cglm libpng egl OpenEXR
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

CPPFLAGS += -Irenderer -Icli -I$(BUILD) -I/usr/include/stb -DEM_VERSION='"$(VERSION)"' \
            $(shell pkg-config --cflags $(PKGS))
CFLAGS  += -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -Wall -Wextra -Werror \
           $(OPT) -g $(SANFLAGS) -MMD -MP
LDFLAGS += $(SANFLAGS) -Wl,--as-needed
LDLIBS  += $(shell pkg-config --libs $(PKGS)) -lstb -lpthread -lm

RENDERER_SRC := $(wildcard renderer/*.c)
CLI_SRC      := $(wildcard cli/*.c)
SHADERS      := $(sort $(wildcard shaders/*.glsl))
TEST_SRC     := $(wildcard tests/unit/test_*.c)

RENDERER_OBJ := $(RENDERER_SRC:%.c=$(BUILD)/%.o) $(BUILD)/shaders_embedded.o
CLI_OBJ      := $(CLI_SRC:%.c=$(BUILD)/%.o)
CLI_LIB_OBJ  := $(filter-out $(BUILD)/cli/main.o,$(CLI_OBJ))
TEST_BIN     := $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/%)
LIB          := $(BUILD)/libemerald.a

ifeq ($(SAN),1)
TARGET := $(BUILD)/emerald
else
TARGET := emerald
endif

.PHONY: all check unit install clean deps demo golden-check golden-update
all: $(TARGET)

$(TARGET): $(BUILD)/cli/main.o $(CLI_LIB_OBJ) $(LIB)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(LIB): $(RENDERER_OBJ)
	$(AR) rcs $@ $^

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
	$(CC) $(CPPFLAGS) $(CFLAGS) -Itests $(LDFLAGS) -o $@ $^ $(LDLIBS)

unit: $(TEST_BIN)

# The test command of the README. EMERALD names the binary under test for tests/cli.
check: $(TARGET) $(TEST_BIN)
	EMERALD=$(abspath $(TARGET)) BUILD=$(abspath $(BUILD)) prove -f $(TEST_BIN) tests/cli/*.t

deps:
	sh scripts/install-deps.sh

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
	rm -rf build build-san emerald

-include $(wildcard $(BUILD)/*/*.d $(BUILD)/*.d)
