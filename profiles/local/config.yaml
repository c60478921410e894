# Local runs: all cores of this machine, keep going past a failed packing, rerun
# incomplete jobs, print the failing command.
cores: all
keep-going: true
rerun-incomplete: true
printshellcmds: true
latency-wait: 5
