# The bare-metal scene runner for QEMU's mps2-an505 (Cortex-M33), built with
# the RP2350 firmware's flags. scripts/target-bench calls it as
#   make -C tools/arm OUT=build/arm
# Outputs in $(OUT): runner.elf, the generated scenes.c and patterns.c, and
# the host generator scene2c.
ROOT    := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/../..)
OUT     ?= $(ROOT)/build/arm
CC      := arm-none-eabi-gcc
HOSTCC  ?= cc
CMAKE   ?= cmake

FW_FLAGS := -mcpu=cortex-m33 -mthumb -march=armv8-m.main+fp+dsp \
            -mfloat-abi=softfp -Os
WARN     := -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes \
            -Wmissing-prototypes
CFLAGS   := $(FW_FLAGS) -std=c11 $(WARN) -g -ffunction-sections \
            -fdata-sections -I$(ROOT)/include -I$(ROOT)/bench \
            -I$(ROOT)/tools/arm
LDFLAGS  := $(FW_FLAGS) -nostartfiles -T $(ROOT)/tools/arm/mps2_an505.ld \
            -Wl,--gc-sections -Wl,-Map,$(OUT)/runner.map

SCENES     := hall maze close crowd
SCENE_FILES := $(SCENES:%=$(ROOT)/bench/scenes/%.scene)
ENGINE_SRC := $(wildcard $(ROOT)/src/engine/*.c)
ENGINE_OBJ := $(ENGINE_SRC:$(ROOT)/src/engine/%.c=$(OUT)/obj/engine/%.o) \
              $(OUT)/obj/engine/patterns.o $(OUT)/obj/engine/pattern_columns.o
RUNNER_OBJ := $(addprefix $(OUT)/obj/, startup.o semihost.o systick.o \
              runner.o scene_run.o scenes.o phases.o)
PHASE_WRAP := -Wl,--wrap=ray_phase_cast -Wl,--wrap=ray_phase_floor \
              -Wl,--wrap=ray_phase_walls -Wl,--wrap=ray_phase_sprites

.PHONY: all clean
all: $(OUT)/runner.elf $(OUT)/libm_probe.elf $(OUT)/libm_probe_host

# The libm probe, for the target and for the host (see libm_probe.c).
$(OUT)/libm_probe.elf: $(addprefix $(OUT)/obj/, startup.o semihost.o libm_probe.o) $(ROOT)/tools/arm/mps2_an505.ld
	$(CC) $(LDFLAGS:runner.map=libm_probe.map) -o $@ $(filter %.o,$^) -lm -lc -lgcc

$(OUT)/libm_probe_host: $(ROOT)/tools/arm/libm_probe.c
	@mkdir -p $(OUT)
	$(HOSTCC) -std=c11 -O2 $(WARN) -DPROBE_HOST -o $@ $< -lm

$(OUT)/runner.elf: $(ENGINE_OBJ) $(RUNNER_OBJ) $(ROOT)/tools/arm/mps2_an505.ld
	$(CC) $(LDFLAGS) $(PHASE_WRAP) -o $@ $(RUNNER_OBJ) $(ENGINE_OBJ) -lm -lc -lgcc

$(OUT)/obj/engine/%.o: $(ROOT)/src/engine/%.c $(wildcard $(ROOT)/src/engine/*.h) $(ROOT)/include/raymite/ray.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -I$(ROOT)/src/engine -c $< -o $@

$(OUT)/obj/engine/patterns.o: $(OUT)/patterns.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@

$(OUT)/obj/engine/pattern_columns.o: $(OUT)/patterns.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $(OUT)/pattern_columns.c -o $@

$(OUT)/patterns.c: $(ROOT)/data/fill-patterns.txt $(ROOT)/tools/gen_patterns.cmake
	@mkdir -p $(OUT)
	$(CMAKE) -DIN=$< -DOUT=$@ -DOUT_COLUMNS=$(OUT)/pattern_columns.c -P $(ROOT)/tools/gen_patterns.cmake

$(OUT)/obj/%.o: $(ROOT)/tools/arm/%.c $(wildcard $(ROOT)/tools/arm/*.h)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -I$(ROOT)/src/engine -c $< -o $@

$(OUT)/obj/scene_run.o: $(ROOT)/bench/scene_run.c $(ROOT)/bench/scene_run.h $(ROOT)/bench/scene.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@

$(OUT)/obj/scenes.o: $(OUT)/scenes.c $(ROOT)/tools/arm/scene_table.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@

$(OUT)/scenes.c: $(OUT)/scene2c $(SCENE_FILES)
	$(OUT)/scene2c $@ $(foreach s,$(SCENES),$(s)=$(ROOT)/bench/scenes/$(s).scene)

$(OUT)/scene2c: $(ROOT)/tools/arm/scene2c.c $(ROOT)/bench/scene.c $(ROOT)/bench/scene.h
	@mkdir -p $(OUT)
	$(HOSTCC) -std=c11 -O2 $(WARN) -I$(ROOT)/include -I$(ROOT)/bench \
	    -o $@ $(ROOT)/tools/arm/scene2c.c $(ROOT)/bench/scene.c -lm

clean:
	rm -rf $(OUT)
