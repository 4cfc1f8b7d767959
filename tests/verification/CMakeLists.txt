# Verification tests: real cases at CI resolution.
