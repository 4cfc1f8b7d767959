<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ShardReader" class="vtkShardReader" label="Shard Result Reader">
      <Documentation short_help="Reads Shard SPH results (.h5)."
                     long_help="Reads a Shard result file: particles by body and material, broken bonds, fragments, FE parts.">
        Reads a Shard result file (format shard-result). Output 0 holds the particles, one block
        per body and in it one per material, with every field as a point array named
        "NAME [UNIT]" and the derived particle_radius [m]; output 1 the broken bonds as line
        cells (draw cracks, or feed Shard Crack Surfaces); output 2 the fragment table; output 3
        the FE parts, one block of hexahedra per part with its node fields as point arrays and its
        element fields as cell arrays, named "NAME [UNIT]".
      </Documentation>
      <StringVectorProperty name="FileName" animateable="0" command="SetFileName"
                            number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The Shard result file (STEM.h5).</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
        <Documentation>The output times of the result, s.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="PointArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Point"/>
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayStatus" label="Fields" command="SetPointArrayStatus"
                            number_of_elements="0" repeat_command="1"
                            number_of_elements_per_command="2" element_types="2 0"
                            information_property="PointArrayInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="PointArrayInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The particle fields to load.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="BodyArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Body"/>
      </StringVectorProperty>
      <StringVectorProperty name="BodyArrayStatus" label="Bodies" command="SetBodyArrayStatus"
                            number_of_elements="0" repeat_command="1"
                            number_of_elements_per_command="2" element_types="2 0"
                            information_property="BodyArrayInfo">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="BodyArrayInfo" function="ArrayList"/>
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>The bodies to load.</Documentation>
      </StringVectorProperty>
      <OutputPort name="Particles" index="0"/>
      <OutputPort name="Broken Bonds" index="1"/>
      <OutputPort name="Fragments" index="2"/>
      <OutputPort name="FE Parts" index="3"/>
      <Hints>
        <ReaderFactory extensions="h5" file_description="Shard Result Files"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
