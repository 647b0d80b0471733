<robot name="r"/>
