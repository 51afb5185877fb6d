<root><log><agent number="0"><path><hplevel><section start.x="0" start.y="0" finish.x="1" finish.y="0" length="1"/></hplevel></path></agent></log></root>
