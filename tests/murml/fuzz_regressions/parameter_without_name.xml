<murml-description>
  <parallel>
    <static slot="HandLocation" value="$"/>
    <static slot="PalmOrientation" value="$$$"/>
  </parallel>
</murml-description>
