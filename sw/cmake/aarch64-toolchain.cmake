# Cross toolchain for the stereovp bare-metal firmware: Debian's
# gcc-aarch64-linux-gnu with picolibc-aarch64-linux-gnu (no Linux userland is
# used: picolibc replaces glibc through its specs file, the BSP replaces crt0).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR aarch64)

set(STEREOVP_CROSS_PREFIX "aarch64-linux-gnu-" CACHE STRING "Prefix of the AArch64 cross tools")
set(STEREOVP_PICOLIBC_SPECS "/usr/lib/picolibc/aarch64-linux-gnu/picolibc.specs"
    CACHE FILEPATH "picolibc GCC specs file")

set(CMAKE_C_COMPILER   "${STEREOVP_CROSS_PREFIX}gcc")
set(CMAKE_ASM_COMPILER "${STEREOVP_CROSS_PREFIX}gcc")
set(CMAKE_OBJCOPY      "${STEREOVP_CROSS_PREFIX}objcopy" CACHE FILEPATH "")
set(CMAKE_OBJDUMP      "${STEREOVP_CROSS_PREFIX}objdump" CACHE FILEPATH "")

# No executables can run at configure time: test the compiler with a library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

include("${CMAKE_CURRENT_LIST_DIR}/firmware_flags.cmake")
list(JOIN STEREOVP_FW_ARCH_FLAGS " " _stereovp_arch_flags)
set(_stereovp_arch_flags "--specs=${STEREOVP_PICOLIBC_SPECS} ${_stereovp_arch_flags}")
set(CMAKE_C_FLAGS_INIT   "${_stereovp_arch_flags}")
set(CMAKE_ASM_FLAGS_INIT "${_stereovp_arch_flags}")
# (the specs file is already in the C flags, which CMake also passes to the link)
list(JOIN STEREOVP_FW_LINK_FLAGS " " CMAKE_EXE_LINKER_FLAGS_INIT)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
