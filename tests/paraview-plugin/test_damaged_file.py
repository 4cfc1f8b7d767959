"""The Shard ParaView plugin on damaged results (docs/results.md, "What the readers check").

    pvpython --force-offscreen-rendering test_damaged_file.py PLUGIN INTACT.h5 DAMAGED.h5...

The intact result loads; each damaged one is still claimed by the reader (CanReadFile: its root
attribute format is intact), and loading it reports the error through vtkErrorMacro (on stderr:
test_damaged_file.sh checks the messages) and gives an empty output, instead of crashing the
ParaView process. Exits 1 with every failed check listed; prints "survived" at the end.
"""
import sys

from paraview import servermanager, simple

failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what)
    if not condition:
        failures.append(what)


def particle_count(data):
    """Points over the leaves (body / material) of the Particles output."""
    count = 0
    for b in range(data.GetNumberOfBlocks()):
        body = data.GetBlock(b)
        if body is None:
            continue
        for m in range(body.GetNumberOfBlocks()):
            leaf = body.GetBlock(m)
            if leaf is not None:
                count += leaf.GetNumberOfPoints()
    return count


plugin, intact, damaged = sys.argv[1], sys.argv[2], sys.argv[3:]
simple.LoadPlugin(plugin, remote=False)

reader = simple.ShardResultReader(FileName=intact)
reader.UpdatePipeline()
intact_count = particle_count(servermanager.Fetch(reader))
check(intact_count > 0, "the intact result loads (%d particles)" % intact_count)
simple.Delete(reader)

factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
for path in damaged:
    claimed = factory.CanReadFile(path, servermanager.ActiveConnection.Session)
    check(claimed and factory.GetReaderName() == "ShardReader",
          "%s is offered to the Shard reader (%s)" % (path, factory.GetReaderName()))
    print("loading %s (the reader reports the damage below)" % path, flush=True)
    damaged_reader = simple.ShardResultReader(FileName=path)
    damaged_reader.UpdatePipeline()
    data = servermanager.Fetch(damaged_reader)
    count = particle_count(data) if data is not None else 0
    check(count == 0, "%s gives no particles (%d)" % (path, count))
    simple.Delete(damaged_reader)

# ParaView goes on: the intact file loads again after the damaged ones.
reader = simple.ShardResultReader(FileName=intact)
reader.UpdatePipeline()
check(particle_count(servermanager.Fetch(reader)) == intact_count,
      "the intact result loads again afterwards")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("survived")
