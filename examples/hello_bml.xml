<!-- A BML 1.0 block: coverbal render examples/hello_bml.xml -o out-bml (docs/bml.md). The beat's stroke meets
     the mark before "ladies"; the nod starts with the word "welcome" of the second mark. -->
<bml xmlns="http://www.bml-initiative.org/bml/bml-1.0" id="bml1">
  <speech id="speech1">
    <text>Good evening <sync id="s1"/> ladies and gentlemen, and <sync id="s2"/> welcome to the show.</text>
  </speech>
  <gesture id="beat1" lexeme="BEAT" mode="RIGHT_HAND" stroke="speech1:s1"/>
  <head id="nod1" lexeme="NOD" start="speech1:s2"/>
  <gesture id="offer1" lexeme="OFFER" mode="BOTH_HANDS" stroke="speech1:s2"/>
</bml>
