name: cycle
faults: &x {rate: 1, again: *x}
