# tclsh tcl_stub.tcl SCRIPT: runs a generated Vivado Tcl or XDC script with every
# command Tcl does not know (the Vivado ones) printed as "CALL <command as a Tcl
# list>" instead of run, returning its last word. A Tcl syntax error, an `error`
# the script raises or a wrong argument count of its own procs ends with status 1.
set script [lindex $argv 0]
set argv {}
set argc 0
proc unknown {args} {
    puts [list CALL {*}$args]
    return [lindex $args end]
}
source $script
