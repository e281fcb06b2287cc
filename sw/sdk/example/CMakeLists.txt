# A firmware app outside the stereovp tree, built against the installed SDK.
cmake_minimum_required(VERSION 3.25)
project(sdk_example LANGUAGES C ASM)
find_package(stereovp-sdk REQUIRED)
stereovp_firmware(sdk_example CONFIG zu9eg SOURCES main.c)
