<?xml version="1.0" encoding="UTF-8"?>
<!-- The multimodal utterance of Kopp & Wachsmuth 2004, Figure 2: two chunks; the gesture belongs to the
     second, its affiliate "this big" with narrow focus on "this"; both hands flat with rounded, open fingers,
     palms facing each other, extended fingers away from the body, at chest height right of centre (the left
     hand mirrors the right). -->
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
