<?xml version="1.0"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:property name="l" value="0.3"/>
  <link name="a"><visual><geometry><box size="${l} 0.1 0.1"/></geometry></visual></link>
</robot>
