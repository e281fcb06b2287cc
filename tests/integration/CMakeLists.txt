# firmware-driven tests of the stereovp binary
