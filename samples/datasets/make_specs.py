# Regenerates seven_datasets.json, planetary.json and smoke.json (run from this directory).
import json
def sc(scene, tag, n, **params):
    d={"scene":scene,"tag":tag,"count":n}
    if params: d["params"]=params
    return d
mount={"height_m":0.45,"pitch_deg":15,"roll_deg":0}
spec={"name":"seven_datasets","seed":2026,
 "description":"Mirrors seed 000 Table 2 (seven datasets: stereo set1-3, ToF set4-7) with the scene kinds of Tables 5/6; tags carry the seed's scene numbers. set7 is 600 snapshots instead of 5461 to keep the run in minutes.",
 "datasets":[
  {"name":"set1","description":"stereo, inside, rescue arena","sensor":"stereo_stoc","mount":mount,
   "scenes":[sc("lab_floor","1 lab floor with black plastic",200,texture=[0.02,0.3],background=[4.5,7]),
             sc("floor_obstacles","1b slightly obstructed floor",60,texture=[0.1,0.4]),
             sc("wall","12 wall very near",48,distance=[0.8,1.5],wall_texture=[0.3,0.8])]},
  {"name":"set2","description":"stereo, outside, university campus","sensor":"stereo_stoc","mount":mount,
   "scenes":[sc("bush","2 bush1 very near",60,distance=[0.4,0.9]),
             sc("grass","4 grass meadow",60),
             sc("hill","5 hill with grass",80,angle=[10,25]),
             sc("tree","6 tree1 very near",40,distance=[0.5,1.0]),
             sc("railing","10 railing very near",40,distance=[0.7,1.2]),
             sc("wall","12 wall very near",38,distance=[0.8,1.5])]},
  {"name":"set3","description":"stereo, outside, university campus","sensor":"stereo_stoc","mount":mount,
   "scenes":[sc("bush","3 bush2 very near",50,distance=[0.4,0.9],radius=[0.7,1.3]),
             sc("grass","7 grass, background sky",70),
             sc("tree","8 tree2 very near",60,distance=[0.5,1.0]),
             sc("tree","9 tree3 very near",60,distance=[0.6,1.2],trunk_radius=[0.15,0.4]),
             sc("slope","11 concrete slope",80,angle=[8,20])]},
  {"name":"set4","description":"ToF, inside, rescue arena","sensor":"sr3000","mount":mount,
   "sunlight":{"probability":0.1,"min":0.2,"max":0.5},
   "scenes":[sc("lab_floor","13 lab floor, background barrels",60,background=[4.5,7]),
             sc("lab_floor","14 lab floor with black plastic",40,reflectivity=[0.05,0.12]),
             sc("boxes","15 boxes very near",60,distance=[0.7,1.3]),
             sc("lab_floor","16 lab floor, dark cave",60,reflectivity=[0.02,0.06],background=0),
             sc("ramp","17 wooden ramp with plastic cover",80,angle=[10,30],distance=[0.3,1.0]),
             sc("cloth","18 red-cloth hanging down",60,distance=[0.7,1.3]),
             sc("stepfield","e random step field",40),
             sc("plateau","curb up",25,height=[0.05,0.35],distance=[0.3,0.8]),
             sc("canyon","curb down",25,height=[0.05,0.35],distance=[0.3,0.8])]},
  {"name":"set5","description":"ToF, outside, university campus","sensor":"sr3000","mount":mount,
   "scenes":[sc("bush","19 bush1 very near",60,distance=[0.6,1.0]),
             sc("bush","20 bush2 very near",60,distance=[0.6,1.0],radius=[0.6,1.2]),
             sc("car","21 car very near",60,distance=[0.7,1.2],yaw=[-20,20]),
             sc("concrete","22 concrete ground1",80),
             sc("grass","23 grass meadow",80),
             sc("hill","24 hill with grass and earth",60,angle=[10,25]),
             sc("rubble","25 concrete with rubble",70,count=[30,70])]},
  {"name":"set6","description":"ToF, outside, university campus","sensor":"sr3000","mount":mount,
   "scenes":[sc("tree","26 tree1 very near",50,distance=[0.6,1.0]),
             sc("concrete","27 concrete ground2",40,background=[5,8]),
             sc("grass","28 grass, background far wall",40,background=[5,7]),
             sc("concrete","29 mix of grass and concrete",35,roughness=[0.005,0.03]),
             sc("grass","30 grass, background near wall",38,background=[3.5,5])]},
  {"name":"set7","description":"ToF, outside, university campus (bright sunlight in part)","sensor":"sr3000","mount":mount,
   "sunlight":{"probability":0.15,"min":0.2,"max":0.6},
   "scenes":[sc("grass","31 grass, background sky",20),
             sc("grass","32 grass, background building1",40,background=[6,12]),
             sc("grass","33 grass, background building2",60,background=[6,12]),
             sc("ramp","34 stone ramp",50,angle=[8,25],distance=[0.3,0.9],roughness=0.02,width=3),
             sc("hill","35 hill1",50,angle=[8,22]),
             sc("tree","36 tree2 very near",60,distance=[0.6,1.0]),
             sc("tree","37 tree3 very near",60,distance=[0.6,1.2]),
             sc("railing","38 railing very near",60,distance=[0.7,1.0]),
             sc("grass","39 grass, background building3",50,background=[6,12]),
             sc("slope","40 concrete slope",50,angle=[8,20]),
             sc("hill","41 grass hill",50,angle=[10,25]),
             sc("wall","42 wall very near",50,distance=[0.7,1.5])]},
 ]}
json.dump(spec,open("seven_datasets.json","w"),indent=1)
for d in spec["datasets"]:
    print(d["name"], sum(s["count"] for s in d["scenes"]))
# Seed 001's sensor looks nearly level: its flat terrain A gives 814 points (816 here at 2 deg down).
planet_mount={"height_m":0.45,"pitch_deg":2,"roll_deg":0}
planet={"name":"planetary","seed":2007,
 "description":"Seed 001: three planetary terrains (A flat regolith, B boulder field, C steep crater rim), 12 samples each, small USARSim-like clouds",
 "datasets":[{"name":"planetary","sensor":"usarsim_tof","mount":planet_mount,
   "scenes":[sc("regolith","A",12),sc("rocks","B",12),sc("crater_rim","C",12)]}]}
json.dump(planet,open("planetary.json","w"),indent=1)
smoke={"name":"smoke","seed":7,"description":"A few snapshots of each sensor and domain for a quick end-to-end check",
 "datasets":[
  {"name":"tof","sensor":"sr3000","mount":mount,"scenes":[sc("lab_floor","floor",3),sc("ramp","ramp",3,angle=[15,25],distance=[0.3,0.6]),sc("wall","wall",2),sc("plateau","plateau",2,height=0.3,distance=0.4)]},
  {"name":"stereo","sensor":"stereo_stoc","mount":mount,"scenes":[sc("grass","grass",2),sc("bush","bush",2)]},
  {"name":"planetary","sensor":"usarsim_tof","mount":planet_mount,"scenes":[sc("regolith","A",2),sc("rocks","B",2),sc("crater_rim","C",2)]}]}
json.dump(smoke,open("smoke.json","w"),indent=1)
