# The same app with plain make: make STEREOVP_SDK=<prefix>/share/stereovp-sdk [CONFIG=zu9eg]
STEREOVP_SDK ?= /usr/local/share/stereovp-sdk
include $(STEREOVP_SDK)/stereovp.mk

sdk_example.elf: obj/main.o $(STEREOVP_BSP_OBJECTS)
	$(STEREOVP_LINK)

obj/main.o: main.c
	@mkdir -p obj
	$(CC) $(CFLAGS) -c -o $@ $<

clean:
	rm -rf obj sdk_example.elf
.PHONY: clean
