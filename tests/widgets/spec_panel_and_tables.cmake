# Tests of the spec panel, plan table and comparison table.
