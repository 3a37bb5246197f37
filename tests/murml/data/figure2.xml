<?xml version="1.0" encoding="UTF-8"?>
<!-- Kopp & Wachsmuth 2004, Figure 2 (reconstructed in ../shared/paper/FIGURES.md). -->
<definition>
  <utterance>
    <specification>
      And now take the bar <time id="t1" chunkborder="true"/>
      and make it <time id="t2"/> this big. <time id="t3"/>
    </specification>
    <behaviorspec id="gesture_1">
      <gesture>
        <affiliate onset="t2" end="t3" focus="this"/>
        <constraints>
          <symmetrical dominant="right_arm" symmetry="SymMS">
            <parallel>
              <static slot="HandShape" value="BSflat(FBround all o)(ThCpart o)"/>
              <static slot="PalmOrientation" value="DirL"/>
              <static slot="ExtFingerOrientation" value="DirA"/>
              <static slot="HandLocation" value="LocChest LocCenterRight LocNorm"/>
            </parallel>
          </symmetrical>
        </constraints>
      </gesture>
    </behaviorspec>
  </utterance>
</definition>
