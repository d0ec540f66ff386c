<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <!-- ==================================================================== -->
    <SourceProxy name="TetGenReader" class="vtkTetGenReader" label="TetGen Mesh Reader">
      <Documentation
        long_help="Reads TetGen's tetrahedral mesh (name.node + name.ele) with each tetrahedron's region attribute as the cell array Label."
        short_help="TetGen .node/.ele tetrahedra with their labels.">
        Reads the tetrahedral mesh TetGen writes, with each tetrahedron's label.

        Input: the result of tetgen -pq1.4AY mesh.smesh: mesh.1.node and mesh.1.ele (choose either file).
        Comments (#) are skipped; node numbering from 0 or 1, as TetGen writes it. Counts that the file
        cannot hold are refused before anything is allocated.

        Output: an unstructured grid of tetrahedra, oriented as VTK expects, with the region attribute
        of -A as the integer cell array Label: for a .smesh written by the TetGen PLC Writer, the label
        each tetrahedron belongs to (the background's label in enclosed pockets). A file without
        attributes (TetGen run without -A) is read with a warning and no Label array.

        Typical pipeline: TetGen PLC Writer → tetgen -pq1.4AY mesh.smesh → TetGen Mesh Reader; colour by
        Label, Threshold it to pick structures, or save it as .vtu for a finite-element program.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>mesh.1.ele, mesh.1.node, or their common stem.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="ele"
                       file_description="TetGen tetrahedral mesh (MultiMaterialMeshing)"/>
      </Hints>
    </SourceProxy>
    <!-- End TetGenReader -->
  </ProxyGroup>
</ServerManagerConfiguration>
