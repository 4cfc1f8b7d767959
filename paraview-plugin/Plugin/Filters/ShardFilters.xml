<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ShardFragments" class="vtkShardFragments" label="Shard Fragments">
      <Documentation short_help="Fragments of a Shard result: the N largest and their statistics."
                     long_help="Keeps the particles of the N heaviest fragments and tables every fragment.">
        Takes the Particles output of the Shard Result Reader (point arrays fragment and mass,
        written by runs with pair damage) at any time step. Output 0: the particles of the
        NumberOfLargest heaviest fragments (0: all) with fragment_rank [1], 0 for the heaviest,
        to colour by fragment. Output 1: one row per fragment, heaviest first: body, particle
        count, mass, centroid, velocity and kinetic energy of the centre of mass, radius of
        gyration.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet"/>
          <DataType value="vtkCompositeDataSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
      </InputProperty>
      <IntVectorProperty name="NumberOfLargest" label="Number Of Largest"
                         command="SetNumberOfLargest" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>How many of the heaviest fragments to keep; 0 keeps all.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MinimumParticles" label="Minimum Particles"
                         command="SetMinimumParticles" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Fragments of fewer particles are left out.</Documentation>
      </IntVectorProperty>
      <OutputPort name="Largest Fragments" index="0"/>
      <OutputPort name="Fragment Statistics" index="1"/>
      <Hints>
        <ShowInMenu category="Shard"/>
      </Hints>
    </SourceProxy>

    <SourceProxy name="ShardCrackSurfaces" class="vtkShardCrackSurfaces"
                 label="Shard Crack Surfaces">
      <Documentation short_help="A surface through the broken bonds of a Shard result."
                     long_help="One facet per broken bond, at its midpoint and normal to it, merged.">
        Takes the Broken Bonds output of the Shard Result Reader. Each broken bond gives a facet
        at its midpoint, normal to it and as wide as the particle spacing (times SizeFactor):
        a square in 3D, a segment in 2D; coincident corners are merged. With Fragment Boundaries
        Only, only the bonds between different fragments. Cell arrays: damage, body,
        bond_length.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
      </InputProperty>
      <DoubleVectorProperty name="SizeFactor" label="Size Factor" command="SetSizeFactor"
                            number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.0"/>
        <Documentation>Facet width over the particle spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FragmentBoundariesOnly" label="Fragment Boundaries Only"
                         command="SetFragmentBoundariesOnly" number_of_elements="1"
                         default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep only the broken bonds between particles of different fragments: the
          surfaces that separate the fragments.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Shard"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
